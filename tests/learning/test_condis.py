"""CONDIS: hand-made data with known answers, the pluggable rules, the scikit-learn contract."""
from __future__ import annotations

import numpy as np
import pytest

from learning.condis import Condis
from learning.errors import NotFittedError


def _clean_split(seed=0, n=80):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 4))
    y = np.where(X[:, 2] >= 0.5, "collision", "normal")
    return X, y


@pytest.mark.parametrize("stop", ["R1.1", "R1.2"])
@pytest.mark.parametrize("transform", ["R5.1", "R5.2"])
@pytest.mark.parametrize("partition", ["binary", "multiway"])
def test_a_clean_split_is_found(stop, transform, partition):
    X, y = _clean_split()
    clf = Condis(stop=stop, transform_features=transform, partition=partition).fit(X, y)
    assert clf.tree_.feature == 2                     # the root tests the one relevant feature
    assert clf.score(X, y) == 1.0
    Xt, yt = _clean_split(seed=1, n=400)
    assert clf.score(Xt, yt) > 0.9


def test_binary_r52_gives_the_single_rule_a_person_would_write():
    X, y = _clean_split()
    clf = Condis(members=1).fit(X, y)
    assert clf.statistics() == {"tree_nodes": 3, "decisions": 1, "rules": 2, "decisions_per_rule": 0.5,
                                "taxonomy_nodes": 0, "taxonomy_leaves": 0, "taxonomy_interior": 0, "depth": 1}
    cut = float(clf.tree_.cuts[0])
    below, above = X[y == "normal", 2].max(), X[y == "collision", 2].min()
    assert below < cut <= above
    text = [str(r) for r in clf.rules(["f0", "f1", "mean_Fz_2of3", "f3"])]
    assert text[0].startswith("∀x: mean_Fz_2of3(x, ]-inf, ") and text[0].endswith("⇒ class(x, normal)")


def test_r12_stops_on_an_irrelevant_feature_r11_does_not():
    rng = np.random.default_rng(5)
    X = rng.normal(size=(120, 1))                     # pure noise
    y = rng.choice(["collision", "normal"], size=120)
    deep = Condis(stop="R1.1").fit(X, y)
    assert deep.statistics()["decisions"] > 3         # R1.1 keeps splitting noise
    stopped = Condis(stop="R1.2").fit(X, y)
    assert stopped.tree_.is_leaf                      # chi-square: not shown relevant at 97.5 %
    assert stopped.predict(X[:1])[0] == max(set(y.tolist()), key=y.tolist().count)


def test_r12_literal_reading_hardly_ever_stops():
    rng = np.random.default_rng(5)
    X = rng.normal(size=(120, 1))
    y = rng.choice(["collision", "normal"], size=120)
    literal = Condis(stop="R1.2", irrelevance="literal").fit(X, y)
    assert literal.statistics()["decisions"] >= Condis(stop="R1.2").fit(X, y).statistics()["decisions"] + 3


def test_multiway_uses_a_feature_once_per_path_and_covers_every_value():
    X, y = _clean_split()
    clf = Condis(partition="multiway", transform_features="R5.1", stop="R1.1").fit(X, y)

    def paths(node, used):
        if node.is_leaf:
            return
        assert node.feature not in used
        assert len(node.children) == len(node.cuts) + 1
        for c in node.children:
            paths(c, used | {node.feature})

    paths(clf.tree_, set())


def test_feature_cost_steers_selection_to_a_cheap_equivalent_feature():
    X, y = _clean_split()
    X = np.c_[X, X[:, 2] * 2.0 + 1.0]                 # column 4: the same information
    assert Condis().fit(X, y).tree_.feature == 2
    assert Condis(feature_cost=[1, 1, 10, 1, 1]).fit(X, y).tree_.feature == 4


def test_discrete_features_branch_on_each_value():
    rng = np.random.default_rng(2)
    tool = rng.integers(0, 3, size=90).astype(float)   # gripper 1..3 coded 0..2
    X = np.c_[tool, rng.normal(size=90)]
    y = np.array(["ok", "wrong_tool", "ok"])[tool.astype(int)]
    clf = Condis(partition="multiway", discrete_features=[0]).fit(X, y)
    assert clf.tree_.feature == 0 and clf.tree_.cuts.tolist() == [0.5, 1.5]
    assert clf.score(X, y) == 1.0


def test_custom_rules_plug_in():
    X, y = _clean_split()
    calls = []

    def transform(Xn, yn, n_classes):
        calls.append(Xn.shape)
        return [np.array([0.5])] * Xn.shape[1]

    clf = Condis(transform_features=transform, classify=lambda counts: int(np.argmin(counts)),
                 stop=lambda Xn, Yn: len(Xn) < 1000).fit(X, y)
    assert clf.tree_.is_leaf and calls == []          # the custom stop ends induction at once
    assert clf.predict(X[:1])[0] == "collision"       # minority class, by the custom R2
    clf = Condis(transform_features=transform, stop="R1.1").fit(X, y)
    assert calls and float(clf.tree_.cuts[0]) == 0.5


def test_init_rule_turns_raw_traces_into_features():
    from learning.features import FeatureExtractor
    from learning.synthetic import make_traces

    traces, y = make_traces(200, seed=3, label_noise=0.0)
    fx = FeatureExtractor()
    clf = Condis(init=lambda T: fx.transform(np.asarray(T).reshape(len(T), 15, 6))).fit(traces.reshape(200, -1), y)
    assert clf.score(traces.reshape(200, -1), y) > 0.95


def test_unfitted_and_bad_input_errors():
    with pytest.raises(NotFittedError):
        Condis().predict(np.zeros((1, 2)))
    X, y = _clean_split()
    clf = Condis().fit(X, y)
    with pytest.raises(ValueError, match="4 features"):
        clf.predict(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="NaN"):
        Condis().fit(np.full((3, 2), np.nan), ["a", "b", "a"])
    with pytest.raises(ValueError, match="stop"):
        Condis(stop="R1.3").fit(X, y)


def test_params_protocol():
    clf = Condis(stop="R1.1", significance=0.1)
    assert clf.get_params()["stop"] == "R1.1"
    assert clf.set_params(transform_features="R5.1").transform_features == "R5.1"
    assert repr(clf) == "Condis(stop='R1.1', transform_features='R5.1', significance=0.1)"
    with pytest.raises(ValueError):
        clf.set_params(nope=1)


@pytest.mark.slow
def test_fit_is_vectorised_enough_for_100k_examples():
    from learning.features import FeatureExtractor
    from learning.synthetic import make_traces

    traces, y = make_traces(20_000, seed=0)
    X = FeatureExtractor().transform(traces)
    clf = Condis().fit(X, y)
    assert clf.score(X, y) > 0.9


# ---- the scikit-learn estimator contract
sklearn = pytest.importorskip("sklearn")
from sklearn.utils.estimator_checks import parametrize_with_checks  # noqa: E402

_NOT_APPLICABLE = {
    # y given as a column vector: scikit-learn wants its own DataConversionWarning, which
    # `learning` cannot raise without importing scikit-learn; we ravel silently instead.
    "check_supervised_y_2d": "ravels a column y without scikit-learn's DataConversionWarning",
    # predict before fit raises learning.errors.NotFittedError, a ValueError as scikit-learn's
    # own is, but not that class (learning does not import scikit-learn); see test_unfitted_...
    "check_estimators_unfitted": "raises learning's NotFittedError, not scikit-learn's class",
    # sample weights are not part of the paper's learners
    "check_sample_weight_equivalence_on_dense_data": "no sample_weight",
    "check_sample_weight_equivalence_on_sparse_data": "no sample_weight",
    "check_sample_weights_not_an_array": "no sample_weight",
    "check_sample_weights_list": "no sample_weight",
    "check_sample_weights_shape": "no sample_weight",
    "check_sample_weights_not_overwritten": "no sample_weight",
    "check_class_weight_classifiers": "no class_weight",
    # sparse input and pandas-specific checks
    "check_estimator_sparse_array": "dense numeric features only",
    "check_estimator_sparse_matrix": "dense numeric features only",
    "check_estimator_sparse_tag": "dense numeric features only",
}


@parametrize_with_checks([Condis()], expected_failed_checks=lambda est: _NOT_APPLICABLE)
def test_sklearn_estimator_checks(estimator, check):
    check(estimator)
