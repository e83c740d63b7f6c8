"""Exported rules, loaded in the real CLIPS engine, classify every training example exactly as predict does."""
from __future__ import annotations

from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest

from learning.condis import Condis
from learning.export import export_rules
from learning.features import FeatureExtractor
from learning.skil import Skil
from learning.synthetic import make_traces

Engine = pytest.importorskip("engine.clips").Engine
TEMPLATES = Path(str(files("kb") / "rules" / "00-templates.clp"))


def _classify_in_clips(clp: Path, X: np.ndarray, names: list[str]) -> list[dict[str, str]]:
    eng = Engine(record=False)
    eng.load_rules([TEMPLATES, clp])               # trust=False: goes through kb.clp first
    eng.assert_facts(("feature", {"episode": i, "name": n, "value": float(v)})
                     for i, row in enumerate(X) for n, v in zip(names, row))
    eng.run()
    out: list[dict[str, str]] = [{} for _ in range(len(X))]
    rules: list[set] = [set() for _ in range(len(X))]
    for f in eng.facts("classification"):
        out[f["episode"]][str(f["attribute"])] = str(f["value"])
        rules[f["episode"]].add(str(f["rule"]))
    assert all(len(r) == 1 for r in rules), "each episode must be classified by exactly one rule"
    return out


@pytest.fixture(scope="module")
def traces():
    T, y = make_traces(160, seed=7, noise=5.0)
    fx = FeatureExtractor()
    return fx.transform(T), y, fx.names_


@pytest.mark.parametrize("partition", ["binary", "multiway"])
@pytest.mark.parametrize("transform", ["R5.1", "R5.2"])
def test_condis_round_trip(tmp_path, traces, partition, transform):
    X, y, names = traces
    clf = Condis(partition=partition, transform_features=transform, stop="R1.1").fit(X, y)
    clp = tmp_path / "learned-approach-grasp.clp"
    clp.write_text(export_rules(clf, "approach-grasp", names))
    got = _classify_in_clips(clp, X, names)
    assert [g["class"] for g in got] == list(clf.predict(X))
    # and on examples never seen (values between and beyond the training cuts)
    X2 = FeatureExtractor().transform(make_traces(60, seed=99, noise=9.0)[0])
    assert [g["class"] for g in _classify_in_clips(clp, X2, names)] == list(clf.predict(X2))


def test_skil_round_trip_and_rule_text(tmp_path, traces):
    from kb.domains import load_domain

    spec = load_domain(files("kb") / "domains" / "approach-grasp.yaml")
    X, y, names = traces
    skil = Skil(spec).fit(X, y)
    text = export_rules(skil, "approach-grasp", names)
    clp = tmp_path / "learned.clp"
    clp.write_text(text)
    assert _classify_in_clips(clp, X, names) == skil.predict_attributes(X)
    n_rules = skil.statistics()["rules"]
    assert text.count("(defrule learned-approach-grasp-") == n_rules
    assert f"(defrule learned-approach-grasp-{n_rules}\n" in text
    assert '"leaf 1: support ' in text and "training error" in text


def test_flat_model_with_label_map_asserts_attribute_values(tmp_path, traces):
    from kb.domains import load_domain

    spec = load_domain(files("kb") / "domains" / "approach-grasp.yaml")
    X, y, names = traces
    clf = Condis().fit(X, y)
    clp = tmp_path / "learned.clp"
    clp.write_text(export_rules(clf, "approach-grasp", names, label_map=spec.label_map))
    got = _classify_in_clips(clp, X, names)
    assert got == [spec.label_map[c] for c in clf.predict(X)]


def test_exported_text_passes_the_static_safety_check(traces):
    clp = pytest.importorskip("kb.clp")
    X, y, names = traces
    text = export_rules(Condis().fit(X, y), "approach-grasp", names)
    assert clp.check_clp(text, "learned.clp") == []


def test_names_that_are_not_clips_symbols_are_refused(traces):
    X, y, names = traces
    clf = Condis().fit(X, y)
    with pytest.raises(ValueError, match="feature name"):
        export_rules(clf, "approach-grasp", ["bad name"] + names[1:])
    with pytest.raises(ValueError, match="domain"):
        export_rules(clf, "approach grasp", names)


def test_rules_scoped_to_an_operation_classify_only_its_deviations(tmp_path, traces):
    """With operation=, each rule first matches the episode's deviation of that operation:
    the rules of several operations loaded together never classify another's trace."""
    X, y, names = traces
    clf = Condis(stop="R1.1").fit(X, y)
    text = export_rules(clf, "transfer", names, operation="transfer")
    for rule in text.split("(defrule ")[1:]:
        patterns = [l.strip() for l in rule.splitlines() if l.strip().startswith("(")]
        assert patterns[0] == "(deviation (episode ?e) (operation transfer))"
    clp = tmp_path / "learned-transfer.clp"
    clp.write_text(text)
    eng = Engine(record=False)
    eng.load_rules([TEMPLATES, clp])
    for i, op in ((0, "transfer"), (1, "approach-ungrasp")):
        eng.assert_fact("deviation", episode=i, node="n", operation=op, kind="sensory")
        eng.assert_facts(("feature", {"episode": i, "name": n, "value": float(v)}) for n, v in zip(names, X[0]))
    eng.run()
    got = {f["episode"]: str(f["value"]) for f in eng.facts("classification")}
    assert got == {0: clf.predict(X[:1])[0]}
    with pytest.raises(ValueError):
        export_rules(clf, "transfer", names, operation="not a symbol")
