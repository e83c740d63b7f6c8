"""The inducer grows a tree level by level (each level's R5.2 cuts in few calls) when no user
rule needs the nodes depth first: the tree must be the one depth-first growth gives, node for
node, down to the ids, cuts, gains and counts (else the speed-up would change learned rules)."""
from __future__ import annotations

import pytest

from kb.model import DomainSpec
from learning.tree import Inducer, LEAF
from learning.condis import Condis
from learning.features import FeatureExtractor
from learning.skil import Skil
from learning.synthetic import CLASSES, make_traces


def _nodes(root):
    return [(n.id, n.kind, n.n, n.depth, n.closed, n.description, n.counts, n.error, n.feature, n.attribute,
             None if n.cuts is None else n.cuts.tolist(), n.p_value, n.gain, [c.id for c in n.children])
            for n in root.walk()]


def _spec():
    failures = [c for c in CLASSES if c != "normal"]
    label_map = {c: ({"behavior": "normal"} if c == "normal" else {"behavior": "failure", "failure_type": c})
                 for c in CLASSES}
    return DomainSpec("synthetic", {"behavior": ["normal", "failure"], "failure_type": failures}, ["behavior"],
                      [("behavior", "failure", ["failure_type"])], None, label_map)


@pytest.mark.parametrize("n, seed", [(300, 0), (2500, 1)])
@pytest.mark.parametrize("make", [lambda: Condis(), lambda: Condis(partition="multiway"),
                                  lambda: Skil(_spec()), lambda: Skil(_spec(), stop="R1.1")],
                         ids=["condis", "condis-multiway", "skil", "skil-R1.1"])
@pytest.mark.slow
def test_level_by_level_growth_gives_the_depth_first_tree(monkeypatch, make, n, seed):
    traces, y = make_traces(n, seed=seed, noise=6.0)
    X = FeatureExtractor().transform(traces)
    levels = _nodes(make().fit(X, y).tree_)
    assert len(levels) > 5 and any(node[1] != LEAF for node in levels)
    monkeypatch.setattr(Inducer, "_grow_by_levels", Inducer._grow)
    depth_first = _nodes(make().fit(X, y).tree_)
    assert levels == depth_first
