"""Settings chosen inside fit: inner cross-validation on the training examples only."""
from __future__ import annotations

import numpy as np
import pytest

from learning import tune
from learning.condis import Condis
from learning.evaluate import fold_ids, cross_validate
from learning.export import export_rules
from learning.skil import Skil
from tests.learning.test_skil import SPEC, _data


def _noisy(n=90, seed=0):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 4))
    y = np.where(X[:, 0] + 0.6 * rng.normal(size=n) > 0.3, "collision",
                 np.where(X[:, 1] > 0.5, "obstruction", "normal"))
    return X, y


def test_auto_settings_are_fitted_attributes_shown_in_the_rule_file():
    X, y = _noisy()
    m = Condis(members=1).fit(X, y)  # one tree: its settings searched for (a vote's members are fixed)
    assert m.stop_ in ("R1.1", "R1.2") and m.transform_features_ in ("R5.1", "R5.2", "midpoints")
    assert m.partition_ in ("binary", "multiway") and 0 < m.confidence_ < 1
    assert m.search_["inner_folds"] == 4 and str(m.search_["chosen"]) in m.search_["errors"]
    assert m.search_["chosen_errors"] == min(m.search_["errors"].values())
    # the parameters stay what the user gave (scikit-learn's contract); the tree is the chosen one's
    assert m.get_params()["stop"] == "auto"
    fixed = Condis(stop=m.stop_, confidence=m.confidence_, transform_features=m.transform_features_,
                   partition=m.partition_).fit(X, y)
    assert (fixed.predict(X) == m.predict(X)).all() and fixed.statistics() == m.statistics()
    header = export_rules(m, "toy", [f"f{i}" for i in range(4)]).splitlines()[0]
    assert f"stop={m.stop_}" in header and f"transform_features={m.transform_features_}" in header
    assert "inner cross-validation" in header


def test_fixed_settings_search_nothing():
    X, y = _noisy()
    m = Condis(stop="R1.2", transform_features="R5.2", partition="multiway").fit(X, y)
    assert m.search_ is None
    assert (m.stop_, m.transform_features_, m.partition_, m.confidence_) == ("R1.2", "R5.2", "multiway", 0.975)
    # one setting left auto: only it varies in the search
    m = Condis(transform_features="R5.1", partition="binary").fit(X, y)
    assert m.transform_features_ == "R5.1" and m.partition_ == "binary"
    assert all(k.endswith("R5.1 binary") for k in m.search_["errors"])


@pytest.mark.parametrize("transform, partition", [("R5.2", "binary"), ("R5.1", "multiway"), ("midpoints", "binary")])
def test_every_stop_rule_is_scored_as_if_its_own_tree_was_grown(transform, partition):
    """The search cuts one tree back per confidence: each score must be the error of a tree grown with it."""
    X, y = _noisy(120, seed=3)
    m = Condis(transform_features=transform, partition=partition).fit(X, y)
    classes, codes = np.unique(y, return_inverse=True)
    ids = tune.inner_fold_ids(codes, 4, 0)
    for key, errors in m.search_["errors"].items():
        stop, _, _ = key.split()
        params = {"stop": "R1.1"} if stop == "R1.1" else {"stop": "R1.2", "confidence": float(stop[5:])}
        wrong = 0
        for f in range(4):
            tr, te = ids != f, ids == f
            est = Condis(transform_features=transform, partition=partition, **params).fit(X[tr], y[tr])
            wrong += int((est.predict(X[te]) != y[te]).sum())
        assert wrong == errors, key


def test_skil_chooses_its_settings_too():
    X, y = _data()
    s = Skil(SPEC).fit(X, y)
    assert s.search_ is not None and s.stop_ in ("R1.1", "R1.2")
    assert s.score(X, y) > 0.95
    r = cross_validate(Skil(SPEC), X, y, folds=4)
    assert r.error_rate < 0.1 and len(r.fold_settings) == 4


def test_a_label_leak_planted_in_the_held_out_fold_is_not_used():
    """Fold 0's examples get a feature that gives their class away; in the training folds it is noise.
    The settings (and every inner score) chosen for fold 0 are those without the leak, and its
    tree never tests the leak: the search saw only the training folds."""
    X, y = _noisy(100, seed=5)
    rng = np.random.default_rng(9)
    ids = fold_ids(len(y), 5, 0)
    held = ids == 0
    clean = np.c_[X, rng.normal(size=len(y))]
    leaky = clean.copy()
    codes = np.unique(y, return_inverse=True)[1]
    leaky[held, 4] = 10.0 * codes[held]
    a = cross_validate(Condis(members=1), clean, y, folds=5)
    b = cross_validate(Condis(members=1), leaky, y, folds=5)
    assert a.fold_settings[0] == b.fold_settings[0]
    fold0 = Condis(members=1).fit(leaky[~held], y[~held])
    assert fold0.search_ == Condis(members=1).fit(clean[~held], y[~held]).search_
    # the leak is strong enough to be used when it is in the training examples
    peeked = Condis(members=1).fit(leaky, y)
    assert any(n.feature == 4 for n in peeked.tree_.walk() if not n.is_leaf)
    assert peeked.search_["errors"] != Condis(members=1).fit(clean, y).search_["errors"]


def test_bad_inner_folds_are_refused():
    X, y = _noisy(30)
    with pytest.raises(ValueError, match="inner_folds"):
        Condis(inner_folds=1).fit(X, y)
    with pytest.raises(ValueError, match="transform_features"):
        Condis(transform_features="R5.9").fit(X, y)
