"""R5.2, second step: the cut points that the classes' intervals make (the paper's method, Fig. 12).

The qualitative values of a feature are the pieces into which all class
intervals cut the line (their intersections); neighbouring pieces where the
same classes occur are merged, and a gap where no class occurs is split at
its middle between its neighbours.
"""
from __future__ import annotations

import numpy as np

from learning.discretize.fit import DEFAULT_SIGNIFICANCE, _present_intervals
from learning.discretize.values import unpad_cuts


def _cut_matrix_from_intervals(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Cut points of every feature from class intervals ``lo``, ``hi`` (classes, features).

    The distinct interval ends split the line into pieces; a piece's class set
    is the classes whose interval covers it. Where the set changes from one
    non-empty piece to the next, a cut is placed: at the shared end when the
    pieces touch, else in the middle of the empty stretch between them. A
    class that takes a single value gets a tiny interval around it (so a
    feature constant within a class still separates it). NaN rows (classes
    absent from the node) are ignored.

    Returns an array (features, K) of sorted cuts padded with ``+inf``.
    Vectorised over features.
    """
    # As in class_intervals: few numpy calls, ufuncs and methods only (nanmax,
    # np.diff, np.any... are Python wrappers that cost more than the work here).
    lo = np.asarray(lo, dtype=np.float64).T  # (F, C), views: nothing below writes into them
    hi = np.asarray(hi, dtype=np.float64).T
    F, C = lo.shape
    absent = np.isnan(lo)
    point = lo == hi  # False for the NaN of absent classes
    if point.any():
        # fmax/fmin skip NaN; every row has a class present (a point one)
        span = np.fmax.reduce(hi, axis=1) - np.fmin.reduce(lo, axis=1)
        scale = np.where(span > 0, span, np.maximum(1.0, np.fmax.reduce(np.abs(lo), axis=1)))
        # never wider than a quarter of the closest two distinct ends: widening keeps their order
        e = np.concatenate((lo, hi), axis=1)
        e.sort(axis=1)
        d = e[:, 1:] - e[:, :-1]
        gap = np.minimum.reduce(np.where(d > 0, d, np.inf), axis=1, initial=np.inf)
        delta = np.minimum(1e-9 * scale, gap / 4.0)[:, None]
        lo = np.where(point, lo - delta, lo)
        hi = np.where(point, hi + delta, hi)
    # absent classes: an empty interval far away that covers no piece
    any_absent = absent.any()
    if any_absent:
        lo_c = np.where(absent, np.inf, lo)
        hi_c = np.where(absent, -np.inf, hi)
        ends = np.concatenate((lo, np.where(absent, np.nan, hi)), axis=1)
    else:
        lo_c, hi_c = lo, hi
        ends = np.concatenate((lo, hi), axis=1)
    ends.sort(axis=1)
    a, b = ends[:, :-1], ends[:, 1:]  # pieces (F, P); NaN sorts last
    P = a.shape[1]
    if P == 0:
        return np.full((F, 0), np.inf)
    present = (lo_c[:, None, :] < b[:, :, None]) & (hi_c[:, None, :] > a[:, :, None])  # (F, P, C)
    nonempty = present.any(axis=2) & (b > a)
    idx = np.where(nonempty, np.arange(P)[None, :], -1)
    last = np.maximum.accumulate(idx, axis=1)
    prev = np.empty_like(last)
    prev[:, 0] = -1
    prev[:, 1:] = last[:, :-1]
    has_prev = nonempty & (prev >= 0)
    pi = np.maximum(prev, 0)
    rows = np.arange(F)[:, None]
    if C <= 8:
        # each piece's class set as one byte (its bits), compared at once
        code = np.packbits(present, axis=2).reshape(F, P)
        changed = has_prev & (code != code[rows, pi])
    else:
        changed = has_prev & (present != present[rows, pi]).any(axis=2)
    b_prev = b[rows, pi]
    cut = np.where(b_prev == a, a, (b_prev + a) / 2.0)
    cut = np.where(changed, cut, np.inf)
    cut.sort(axis=1)
    # rows are sorted, so the column minima are too: k = the columns holding a finite cut
    k = int(cut.min(axis=0).searchsorted(np.inf)) if F else 0
    return cut[:, :k]


def class_interval_cut_matrix(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> np.ndarray:
    """R5.2 cuts of every column of ``X`` as a padded matrix (see :func:`class_interval_cuts`)."""
    # classes absent from the node add nothing to the pieces: leave them out
    got = _present_intervals(X, y, n_classes, significance)
    if got is None:
        return np.full((np.shape(X)[1], 0), np.inf)
    return _cut_matrix_from_intervals(got[1], got[2])


def unit_cut_matrices(units, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> list[np.ndarray]:
    """R5.2 cut matrices of several nodes at once: ``units`` is a list of ``(X, y)`` with the same
    columns, ``y`` codes below ``n_classes``, none empty. Each matrix is the one
    :func:`class_interval_cut_matrix` gives for that unit alone, bit for bit; one call costs
    about what one node costs, the arrays being small (the inducer batches a split's children)."""
    U = len(units)
    X = np.concatenate([u[0] for u in units])
    y = np.concatenate([np.asarray(u[1], dtype=np.int64) + i * n_classes for i, u in enumerate(units)])
    f = X.shape[1]
    G = U * n_classes
    present, lo, hi = _present_intervals(X, y, G, significance, unit_classes=n_classes)
    if present is not None:  # absent classes as NaN rows: they add nothing to the pieces
        lo_all, hi_all = np.full((G, f), np.nan), np.full((G, f), np.nan)
        lo_all[present], hi_all[present] = lo, hi
        lo, hi = lo_all, hi_all
    # one row of the cut matrix per (unit, feature): rows are independent in _cut_matrix_from_intervals
    rows_lo = lo.reshape(U, n_classes, f).transpose(1, 0, 2).reshape(n_classes, U * f)
    rows_hi = hi.reshape(U, n_classes, f).transpose(1, 0, 2).reshape(n_classes, U * f)
    cut = _cut_matrix_from_intervals(rows_lo, rows_hi)
    out = []
    for i in range(U):
        block = cut[i * f:(i + 1) * f]
        k = int(block.min(axis=0).searchsorted(np.inf)) if block.shape[1] else 0
        out.append(block[:, :k])
    return out


def class_interval_cuts(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> list[np.ndarray]:
    """R5.2: the cut points of each column of ``X`` (n, f) from the intervals of the classes ``y`` (codes)."""
    return unpad_cuts(class_interval_cut_matrix(X, y, n_classes, significance))

