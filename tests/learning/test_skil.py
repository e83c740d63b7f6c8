"""SKIL: enabling triples open the right attributes, the hierarchy and the tree come out of one induction."""
from __future__ import annotations

import numpy as np
import pytest

from kb.model import DomainSpec
from learning.tree import H_LEAF, H_NODE, LEAF, TEST
from learning.errors import DataError
from learning.skil import Skil

# Table II of the paper, with the UCI-style labels
SPEC = DomainSpec(
    "approach-ungrasp",
    {"behavior": ["normal", "failure"], "part_status": ["ok", "moved", "lost"],
     "failure_type": ["collision", "obstruction"], "collision_type": ["part", "tool", "front"]},
    ["behavior", "part_status"],
    [("behavior", "failure", ["failure_type"]), ("failure_type", "collision", ["collision_type"])],
    None,
    {"normal": {"behavior": "normal", "part_status": "ok"},
     "front_moved": {"behavior": "failure", "part_status": "moved", "failure_type": "collision",
                     "collision_type": "front"},
     "tool_lost": {"behavior": "failure", "part_status": "lost", "failure_type": "collision",
                   "collision_type": "tool"},
     "obstruction": {"behavior": "failure", "part_status": "moved", "failure_type": "obstruction"}},
)


def _data(n_per=30, seed=0):
    """Feature 0 separates normal from failure, 1 collision from obstruction, 2 front from tool."""
    rng = np.random.default_rng(seed)
    labels = np.repeat(["normal", "front_moved", "tool_lost", "obstruction"], n_per)
    X = rng.normal(size=(len(labels), 4))
    X[labels != "normal", 0] += 8
    X[labels == "obstruction", 1] += 8
    X[labels == "tool_lost", 2] += 8
    return X, labels


def test_hierarchy_closes_attributes_level_by_level():
    X, y = _data()
    skil = Skil(SPEC).fit(X, y)
    root = skil.tree_
    assert root.kind == TEST and root.feature == 0   # behavior is decided first, on feature 0
    normal, failure = sorted(root.children, key=lambda c: c.description["behavior"] == "failure")
    assert normal.kind == H_LEAF and normal.closed == {"behavior": "normal", "part_status": "ok"}
    # behavior=failure opens failure_type (enabling triple); part_status stays open
    assert failure.kind == H_NODE and failure.closed == {"behavior": "failure"}
    assert failure.feature in (1, 2)
    assert skil.score(X, y) == 1.0
    stats = skil.statistics()
    assert stats["taxonomy_nodes"] == stats["taxonomy_leaves"] + stats["taxonomy_interior"]
    assert stats["taxonomy_interior"] >= 2 and stats["taxonomy_leaves"] >= 3


def test_enabling_triples_open_only_what_a_value_enables():
    X, y = _data()
    skil = Skil(SPEC).fit(X, y)
    for node in skil.tree_.walk():
        if not node.is_leaf or node.n == 0:
            continue
        d = node.description
        # collision_type only ever appears under failure_type=collision, failure_type under failure
        assert ("failure_type" in d) == (d["behavior"] == "failure")
        assert ("collision_type" in d) == (d.get("failure_type") == "collision")
    out = skil.predict_attributes(X[[0, 30, 60, 90]])
    assert out == [SPEC.label_map[k] for k in ("normal", "front_moved", "tool_lost", "obstruction")]
    assert list(skil.predict(X[[0, 90]])) == ["normal", "obstruction"]


def test_rules_at_several_levels():
    X, y = _data()
    skil = Skil(SPEC).fit(X, y)
    concept = skil.concept_rules([f"f{i}" for i in range(4)])
    sizes = sorted({len(r.conclusion) for r in concept})
    assert sizes[0] == 1 and sizes[-1] >= 3          # behavior alone ... a full description
    text = str(next(r for r in concept if r.conclusion == {"behavior": "failure"}))
    assert text.startswith("∀x: f0(x, [") and text.endswith("⇒ behavior(x, failure)")
    assert "H_NODE behavior=failure" in skil.hierarchy_text()


def test_partly_labelled_examples_do_not_close_unknown_attributes():
    # UCI-style: failures say nothing of part_status or collision_type
    spec = DomainSpec("lp4", SPEC.attributes, SPEC.top_level, SPEC.enabling, None,
                      {"normal": {"behavior": "normal", "part_status": "ok"},
                       "collision": {"behavior": "failure", "failure_type": "collision"},
                       "obstruction": {"behavior": "failure", "failure_type": "obstruction"}})
    X, y = _data()
    y = np.where(y == "front_moved", "collision", np.where(y == "tool_lost", "collision", y))
    skil = Skil(spec).fit(X, y)
    assert skil.tree_.kind in (TEST, LEAF)           # part_status is not closed to "ok" at the root
    pred = skil.predict_attributes(X[[0, 30]])
    assert pred[0] == {"behavior": "normal", "part_status": "ok"}
    assert pred[1] == {"behavior": "failure", "failure_type": "collision"}   # nothing borrowed from normals
    assert skil.score(X, y) == 1.0


def test_r12_stops_on_irrelevant_features():
    rng = np.random.default_rng(1)
    X = rng.normal(size=(120, 2))
    y = rng.choice(["normal", "obstruction"], size=120)
    assert Skil(SPEC, stop="R1.2").fit(X, y).tree_.is_leaf
    assert not Skil(SPEC, stop="R1.1").fit(X, y).tree_.is_leaf


def test_labels_outside_the_label_map_are_refused():
    X, y = _data()
    y = y.copy()
    y[3] = "mystery"
    with pytest.raises(DataError) as e:
        Skil(SPEC).fit(X, y)
    assert e.value.code == "LD111" and "mystery" in str(e.value)
    with pytest.raises(DataError):
        Skil(SPEC).fit(X[:1], attributes=[{"behavior": "exploded"}])


def test_builtin_domain_specs_load_by_name(uci_dir):
    from learning.formats import read_uci
    from learning.features import FeatureExtractor

    ds = read_uci(uci_dir / "lp1.data")
    X = FeatureExtractor().transform(ds.traces)
    skil = Skil("approach-grasp").fit(X, ds.labels)
    stats = skil.statistics()
    assert stats["taxonomy_interior"] >= 1 and stats["taxonomy_leaves"] >= 2
    assert skil.score(X, ds.labels) > 0.9
