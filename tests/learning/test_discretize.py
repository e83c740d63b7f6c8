"""Signals to symbols: Sturges counts, the chi-square choice of distribution, class-interval cuts."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from learning.discretize import (class_interval_cuts, class_intervals, equal_width_cuts, fit_distributions,
                                 qualitative_values, sturges)


@pytest.mark.parametrize("n, k", [(1, 1), (2, 2), (8, 4), (9, 5), (88, 8), (117, 8), (128, 8), (129, 9)])
def test_sturges_counts(n, k):
    assert sturges(n) == k
    if n > 2:  # numpy's "sturges" bin count is the same number
        assert k == len(np.histogram_bin_edges(np.arange(n), bins="sturges")) - 1


def test_equal_width_gives_sturges_intervals_of_equal_length():
    x = np.linspace(-10, 30, 117)[:, None]
    cuts = equal_width_cuts(x)[0]
    assert len(cuts) == sturges(117) - 1
    widths = np.diff(np.r_[-10, cuts, 30])
    np.testing.assert_allclose(widths, 40 / 8)


@pytest.mark.parametrize("dist, draw", [
    ("normal", lambda r: r.normal(5.0, 2.0, 600)),
    ("exponential", lambda r: 3.0 + r.exponential(4.0, 600)),
    ("exponential", lambda r: 10.0 - r.exponential(2.0, 600)),   # skewed the other way
    ("uniform", lambda r: r.uniform(-4.0, 9.0, 600)),
])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_chi_square_picks_the_distribution_the_sample_came_from(dist, draw, seed):
    fit = fit_distributions(draw(np.random.default_rng(seed)))
    assert fit.distribution == dist, fit.chi2
    assert fit.chi2[dist] == min(fit.chi2.values())


def test_significance_drops_rare_values_of_a_class():
    rng = np.random.default_rng(4)
    x = np.r_[rng.normal(0, 1, 400), [9.0]]           # one far outlier
    fit = fit_distributions(x, significance=0.05)
    assert fit.high < 9.0                              # the outlier is not a value the class takes
    assert fit_distributions(x, significance=1e-9).high == 9.0   # unless nothing is dropped


def test_class_intervals_intersect_into_qualitative_values():
    # Fig. 12: class A on [0, 10], class B on [6, 16]: values A-only, A-and-B, B-only
    x = np.r_[np.linspace(0, 10, 50), np.linspace(6, 16, 50)][:, None]
    y = np.r_[np.zeros(50, int), np.ones(50, int)]
    cuts = class_interval_cuts(x, y, 2, significance=0.01)[0]
    assert len(cuts) == 2
    assert 5.5 < cuts[0] < 7.0 and 9.0 < cuts[1] < 10.5
    names = [str(v) for v in qualitative_values("mean_Fz_2of3", cuts)]
    assert names[0].startswith("mean_Fz_2of3 in ]-inf, ") and names[-1].endswith("+inf[")


def test_separated_classes_are_cut_in_the_gap():
    x = np.r_[np.full(10, 1.0), np.full(10, 3.0)][:, None]  # constant classes
    y = np.r_[np.zeros(10, int), np.ones(10, int)]
    assert class_interval_cuts(x, y, 2)[0].tolist() == [2.0]


def test_a_class_absent_from_the_node_is_ignored():
    x = np.linspace(0, 1, 20)[:, None]
    lo, hi = class_intervals(x, np.zeros(20, int), 3)
    assert np.isnan(lo[1, 0]) and np.isnan(hi[2, 0])
    assert class_interval_cuts(x, np.zeros(20, int), 3)[0].size == 0


@settings(max_examples=80, deadline=None)
@given(values=st.lists(st.floats(-1e4, 1e4, allow_nan=False), min_size=2, max_size=60),
       labels=st.lists(st.integers(0, 2), min_size=60, max_size=60),
       sig=st.sampled_from([0.01, 0.05, 0.2]))
def test_cuts_are_sorted_finite_and_inside_the_data(values, labels, sig):
    x = np.asarray(values)[:, None]
    y = np.asarray(labels[: len(values)])
    for cuts in (class_interval_cuts(x, y, 3, sig)[0], equal_width_cuts(x)[0]):
        assert np.all(np.isfinite(cuts))
        assert np.all(np.diff(cuts) > 0)
        if len(cuts):
            assert x.min() <= cuts[0] and cuts[-1] <= x.max()
        # every value falls in exactly one qualitative value
        vals = qualitative_values("f", cuts)
        for v in x[:, 0]:
            assert sum(q.contains(v) for q in vals) == 1


@settings(max_examples=40, deadline=None)
@given(shift=st.floats(-1e3, 1e3), scale=st.floats(0.1, 100.0), seed=st.integers(0, 10_000))
def test_cuts_move_with_the_data(shift, scale, seed):
    """Discretisation is affine-equivariant: shifting/scaling the feature shifts/scales the cuts."""
    rng = np.random.default_rng(seed)
    x = np.r_[rng.normal(0, 1, 30), rng.normal(4, 1, 30)][:, None]
    y = np.r_[np.zeros(30, int), np.ones(30, int)]
    base = class_interval_cuts(x, y, 2)[0]
    moved = class_interval_cuts(x * scale + shift, y, 2)[0]
    np.testing.assert_allclose(moved, base * scale + shift, rtol=1e-7, atol=1e-6 * scale)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), n_units=st.integers(2, 4), n_classes=st.integers(1, 10),
       big=st.booleans(), sig=st.sampled_from([0.02, 0.05, 0.3]))
def test_cuts_of_several_nodes_at_once_are_each_nodes_own(seed, n_units, n_classes, big, sig):
    """The inducer makes a split's children's R5.2 cuts in one call: they must be, bit for bit,
    the cuts each child would make alone (else batching would change the learned rules)."""
    from learning.discretize import class_interval_cut_matrix, unit_cut_matrices

    rng = np.random.default_rng(seed)
    units = []
    for u in range(n_units):
        n = int(rng.integers(1, 300 if big else 60))  # Sturges counts on both sides of 8 bins
        x = np.round(rng.normal(size=(n, 3)) * 10 ** rng.integers(0, 3), int(rng.integers(0, 3)))
        x[:, 2] = 4.0  # a constant column
        y = rng.integers(0, n_classes, size=n)
        units.append((x, y))
    for (x, y), got in zip(units, unit_cut_matrices(units, n_classes, sig)):
        want = class_interval_cut_matrix(x, y, n_classes, sig)
        assert got.shape == want.shape and np.array_equal(got, want)
