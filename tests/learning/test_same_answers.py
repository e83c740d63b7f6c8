"""The fast path of flat midpoint trees (the vote's members, the tree beside the vote, the inner
search's midpoint trees) must learn what the general inducer learns: the same trees node for node,
and so the same predictions, confidences and chosen settings as the code before it (saved in
tests/learning/data/same_answers.json by ``python -m tests.learning.same_answers``)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from learning.condis import Condis
from learning.ensemble import RuleEnsemble
from learning.learner import CondisTree
from learning.tree import (Inducer, LEAF, TEST, binary_arrays, independence_p_value, route_binary,
                           route_nearness)
from learning.tree.flat import two_row_p_value
from tests.learning.same_answers import DEV, answers, problems, synthetic

REFERENCE = Path(__file__).parent / "data" / "same_answers.json"


def _nodes(root):
    return [(n.id, n.kind, n.n, n.depth, n.closed, n.description, n.counts, n.error, n.feature, n.attribute,
             None if n.cuts is None else n.cuts.tolist(), n.p_value, n.gain, [c.id for c in n.children])
            for n in root.walk()]


def _trees(est):
    if isinstance(est, RuleEnsemble):
        return [_nodes(m.tree_) for m in est.members_]
    out = [_nodes(est.tree_)]
    if getattr(est, "ensemble_", None) is not None:
        out += [_nodes(m.tree_) for m in est.ensemble_.members_]
    return out


def _awkward(seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Window features with ties, and pairs of neighbouring floats (whose midpoint rounds onto one)."""
    X, y = synthetic(90, 3, seed)
    X = np.round(X, 1)
    rows = np.arange(0, 90, 3)
    X[rows, 4] = np.nextafter(X[rows + 1, 4], np.inf)  # just above another example's value
    X[rows, 7] = 1.0
    X[rows + 1, 7] = np.nextafter(1.0, 2.0)
    X[rows + 2, 9] = np.finfo(np.float64).max / (1 + (rows % 2))  # midpoints past the largest float
    return X, y


@pytest.mark.parametrize("make", [lambda: Condis(), lambda: Condis(members=1),
                                  lambda: CondisTree(stop="R1.2", transform_features="midpoints", partition="binary"),
                                  lambda: CondisTree(stop="R1.1", transform_features="midpoints", partition="binary",
                                                     max_depth=3, min_split=6),
                                  lambda: RuleEnsemble(n_estimators=8, method="bagging"),
                                  lambda: RuleEnsemble(n_estimators=6, method="boosting")],
                         ids=["vote", "one-tree-searched", "R1.2", "depth-limit", "bagging", "boosting"])
@pytest.mark.parametrize("data", [lambda: synthetic(117, 3, 5), lambda: _awkward(0)], ids=["plain", "ties-neighbours"])
def test_fast_path_grows_the_general_inducers_trees(monkeypatch, make, data):
    X, y = data()
    fast = make().fit(X, y)
    trees = _trees(fast)
    assert sum(len(t) for t in trees) > 5 and any(node[1] == TEST for t in trees for node in t)
    monkeypatch.setattr(Inducer, "fast", False)
    general = make().fit(X, y)
    assert _trees(general) == trees
    assert fast.predict(X).tolist() == general.predict(X).tolist()


def test_neighbouring_floats_are_cut_where_a_comparison_puts_them():
    # two classes that differ by one unit in the last place: the midpoint rounds onto the lower
    # value, so comparing with the cut sends both to the right; no test separates them
    X = np.array([[1.0], [np.nextafter(1.0, 2.0)], [3.0], [4.0]])
    y = np.array(["a", "b", "b", "b"])
    tree = CondisTree(stop="R1.1", transform_features="midpoints", partition="binary").fit(X, y).tree_
    kinds = [n.kind for n in tree.walk()]
    assert kinds.count(TEST) >= 1 and kinds.count(LEAF) >= 2
    assert all(n.cuts[0] > 1.0 for n in tree.walk() if n.kind == TEST)


def test_two_row_p_value_is_the_numpy_one():
    rng = np.random.default_rng(0)
    for _ in range(3000):
        C = int(rng.integers(2, 7))
        table = rng.integers(0, int(rng.integers(1, 50)), size=(2, C)).astype(np.float64)
        if rng.random() < 0.3:
            table[:, rng.integers(0, C)] = 0.0
        if rng.random() < 0.05:
            table[rng.integers(0, 2)] = 0.0
        assert two_row_p_value(table) == independence_p_value(table), table


def _reference():
    return json.loads(REFERENCE.read_text())


@pytest.mark.parametrize("name", ["synthetic-117-3-s0", "synthetic-60-4-s1"])
def test_same_answers_as_before_on_synthetic_problems(name):
    X, y = problems(dev=False)[name]
    assert answers(X, y) == _reference()[name]


@pytest.mark.slow
@pytest.mark.parametrize("name", DEV)
def test_same_answers_as_before_on_development_problems(name):
    from bench.learning_problems import DEV_PROBLEMS, SIM_EPISODES, sim_cache

    spec = next(p for p in DEV_PROBLEMS if p[0] == name)
    if not (sim_cache() / f"{spec[1]}-s{spec[2]}-n{SIM_EPISODES}-p0.25.db").is_file():
        pytest.skip(f"the simulated store of {name} is not in {sim_cache()} (python -m bench.bench_learning --dev makes it)")
    from bench.learning_problems import sim_problems

    X, y = sim_problems([spec])[name]
    assert answers(X, y) == _reference()[name]


def test_routing_a_level_at_a_time_is_routing_node_by_node():
    X, y = _awkward(1)
    ens = RuleEnsemble(n_estimators=6, method="bagging").fit(X, y)
    probe = np.vstack([X, X + 0.05, X[:, ::-1]])
    for member in ens.members_:
        arrays = binary_arrays(member.tree_)
        assert arrays is not None
        ids, near = route_binary(arrays, probe, ens.feature_scale_)
        ids0, near0 = route_nearness(member.tree_, probe, ens.feature_scale_)
        assert ids.tolist() == ids0.tolist() and near.tolist() == near0.tolist()
    multiway = CondisTree(stop="R1.1", transform_features="R5.1", partition="multiway").fit(X, y)
    assert binary_arrays(multiway.tree_) is None


@pytest.mark.parametrize("params", [{"method": "bagging"}, {"method": "bagging", "weighting": "shares"},
                                    {"method": "boosting"}], ids=["nearness", "shares", "boosting"])
def test_tally_is_each_members_leaf_votes_added_up(params):
    X, y = synthetic(80, 3, 7)
    ens = RuleEnsemble(n_estimators=5, **params).fit(X, y)
    want = np.zeros((len(X), len(ens.classes_)), dtype=np.int64)
    for member, votes in zip(ens.members_, ens.votes_):
        leaves, near = route_nearness(member.tree_, X, getattr(ens, "feature_scale_", np.ones(X.shape[1])))
        for r, (leaf, d) in enumerate(zip(leaves.tolist(), near.tolist())):
            for c, w in votes[leaf].items():
                if ens.near_:
                    f = d / (d + ens.nearness) if np.isfinite(d) else 1.0
                    want[r, c] += int(np.floor(w * f + 0.5))
                else:
                    want[r, c] += w
    assert ens.tally(X).tolist() == want.tolist()
