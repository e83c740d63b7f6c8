"""Evaluation: LOO/k-fold errors, the paper's tables, Fig. 21, and the targets on the real UCI data."""
from __future__ import annotations

import numpy as np
import pytest

from learning.condis import AUTO_MEMBERS, Condis
from learning.evaluate import condis_table, cross_validate, format_table, plot_value_errors, value_errors
from learning.features import FeatureExtractor
from learning.skil import Skil
from learning.synthetic import make_traces


def test_loo_counts_each_held_out_error_once():
    # one example of class "b" among "a"s: LOO must misclassify exactly it
    X = np.r_[np.zeros((9, 1)), [[0.0]]]
    y = ["a"] * 9 + ["b"]
    r = cross_validate(Condis(), X, y)
    assert (r.n_examples, r.n_errors, r.folds) == (10, 1, 10)
    assert r.predicted[9] == {"class": "a"}


def test_kfold_partitions_all_examples():
    T, y = make_traces(120, seed=2, label_noise=0.0)
    X = FeatureExtractor().transform(T)
    r = cross_validate(Condis(), X, y, folds=5)
    assert r.folds == 5 and r.n_examples == 120 and all(p is not None for p in r.predicted)
    assert r.error_rate < 0.15


def test_table_layout_and_value_errors(tmp_path):
    T, y = make_traces(80, seed=4)
    X = FeatureExtractor().transform(T)
    cols = condis_table(X, y, spec="approach-grasp", folds=4)
    assert list(cols) == ["CONDIS R1.1 R5.1", "CONDIS R1.1 R5.2", "CONDIS R1.2 R5.1", "CONDIS R1.2 R5.2", "SKIL"]
    text = format_table(cols)
    assert text.splitlines()[1].startswith("Number of Tree Nodes")
    assert "Number of Taxonomy Nodes" in text and "Error Rate" in text
    for c in cols.values():
        assert c["tree_nodes"] == c["decisions"] + c["rules"]
        assert c["decisions_per_rule"] == pytest.approx(c["decisions"] / c["rules"])
    r = cross_validate(Skil("approach-grasp"), X, y, folds=4)
    rows = value_errors(r)
    by = {(row["attribute"], row["value"]): row for row in rows}
    assert by[("behavior", "normal")]["n_examples"] == int(np.sum(y == "normal"))
    png = plot_value_errors(rows, tmp_path / "fig21.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _uci(uci_dir, name):
    from learning.formats import read_uci

    ds = read_uci(uci_dir / f"{name}.data")
    return FeatureExtractor().transform(ds.traces), np.asarray(ds.labels)


@pytest.mark.parametrize("name, reference", [("lp1", 0.182), ("lp4", 0.137)])
def test_paper_settings_beat_the_sklearn_tree_reference_on_uci(uci_dir, name, reference):
    """README reference: scikit-learn entropy tree on the same 30 features, leave-one-out.
    The fixed settings R1.2/R5.2/binary were chosen looking at LP1 and LP4 (not a fair test of them)."""
    X, y = _uci(uci_dir, name)
    r = cross_validate(Condis(stop="R1.2", transform_features="R5.2", partition="binary"), X, y)
    assert r.error_rate <= reference
    assert r.statistics["rules"] <= 30               # one readable rule set


@pytest.mark.parametrize("name, tree_errors", [("lp1", 16), ("lp4", 16)])
@pytest.mark.slow
def test_default_condis_within_two_errors_of_the_sklearn_tree_on_uci(uci_dir, name, tree_errors):
    """The defaults choose their settings inside each fit (nested leave-one-out): at most 2 errors
    more than scikit-learn's entropy tree on the same features (16 on LP1, 16 on LP4)."""
    X, y = _uci(uci_dir, name)
    r = cross_validate(Condis(), X, y)
    assert r.n_errors <= tree_errors + 2
    # a vote of bagged trees answers (the rules of every member, each a few conditions long)
    assert r.settings["members"] == AUTO_MEMBERS and r.statistics["rules"] <= 15 * AUTO_MEMBERS


@pytest.mark.slow
def test_skil_learns_a_hierarchy_on_lp1(uci_dir):
    X, y = _uci(uci_dir, "lp1")
    r = cross_validate(Skil("approach-grasp"), X, y)
    assert r.error_rate < 0.25
    assert r.statistics["taxonomy_interior"] >= 1 and r.statistics["taxonomy_leaves"] >= 3
