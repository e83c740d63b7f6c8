"""Abstention: a learned classification not confident enough at a level stops at the level above,
and the operator is asked from there down."""
from __future__ import annotations

import numpy as np
import pytest

from engine.clips import Engine
from engine.plans import PlanNode
from engine.supervisor.diagnoser import Diagnoser
from engine.supervisor.monitor import Symptom
from engine.tutor import Trainer
from kb.loader import load_kb

OP = "approach-ungrasp"
# behavior and part_status are top level; failure_type is enabled by behavior = failure,
# collision_type by failure_type = collision (paper Table II)
VALUES = {"behavior": "failure", "part_status": "moved", "failure_type": "collision", "collision_type": "tool"}


def _rules(errors: dict[str, float], support: int = 40) -> str:
    facts = "\n".join(f"  (assert (classification (episode ?e) (attribute {a}) (value {v}) "
                      f"(rule learned-{OP}-1) (support {support}) (error {errors[a]!r})))"
                      for a, v in VALUES.items())
    return (f"(defrule learned-{OP}-1\n  (deviation (episode ?e) (operation {OP}))\n"
            f"  (feature (episode ?e) (name mean_Fz_1of3))\n  =>\n{facts})\n")


def _diagnose(tmp_path, errors, min_confidence=0.5, support=40):
    kb = load_kb()
    engine = Engine(kb)
    assert Trainer(kb, engine, None, tmp_path / "learned").install(OP, _rules(errors, support))["loaded"]
    w = np.zeros((40, 6))
    w[20:, 0] += 40.0
    diag = Diagnoser(kb, engine, min_confidence=min_confidence)
    d = diag.diagnose("ep-1", Symptom(kind="deviation", node=PlanNode(id="n1", operator=OP), operation=OP,
                                      breach={"channel": "Fx", "sample": 20, "amount": 30.0}, window=w, sensors={}))
    return d, diag


def test_an_unconfident_level_stops_the_diagnosis_at_the_level_above(tmp_path):
    d, _ = _diagnose(tmp_path, {"behavior": 0.0, "part_status": 0.05, "failure_type": 0.6, "collision_type": 0.1})
    # failure_type is not confident (0.40 < 0.5); collision_type below it goes too, whatever its own confidence
    assert d.attributes == {"behavior": "failure", "part_status": "moved"}
    assert d.needs_operator and "failure_type" in d.reason
    assert not any("collision" in n for n in d.path)
    confident, _ = _diagnose(tmp_path, {a: 0.0 for a in VALUES})
    assert confident.attributes == VALUES and not confident.needs_operator
    assert "collision-in-tool" in confident.path


@pytest.mark.parametrize("seed", range(6))
def test_abstention_never_answers_below_the_level_it_was_confident_at(tmp_path, seed):
    rng = np.random.default_rng(seed)
    errors = {a: float(round(rng.choice([0.0, 0.2, 0.45, 0.7]), 2)) for a in VALUES}
    threshold = float(rng.choice([0.4, 0.5, 0.7]))
    d, diag = _diagnose(tmp_path, errors, threshold)
    conf = {a: (40 * (1 - e) + 1) / 42 for a, e in errors.items()}
    # the answer is what is confident along the hierarchy and nothing under a level that is not
    expected = {}
    for a in ("behavior", "part_status"):
        if conf[a] >= threshold:
            expected[a] = VALUES[a]
    if "behavior" in expected and conf["failure_type"] >= threshold:
        expected["failure_type"] = VALUES["failure_type"]
        if conf["collision_type"] >= threshold:
            expected["collision_type"] = VALUES["collision_type"]
    assert d.attributes == expected
    for a in d.attributes:
        assert diag.confidence({"support": 40, "error": errors[a]}) >= threshold
    assert d.needs_operator == (expected != VALUES)


def test_a_normal_verdict_on_too_few_examples_does_not_dismiss_a_deviation(tmp_path):
    kb = load_kb()
    engine = Engine(kb)
    text = (f"(defrule learned-{OP}-1\n  (deviation (episode ?e) (operation {OP}))\n"
            f"  (feature (episode ?e) (name mean_Fz_1of3))\n  =>\n"
            f"  (assert (classification (episode ?e) (attribute behavior) (value normal) (rule learned-{OP}-1) "
            f"(support 2) (error 0.0))))\n")
    assert Trainer(kb, engine, None, tmp_path / "learned").install(OP, text)["loaded"]
    w = np.zeros((40, 6))
    d = Diagnoser(kb, engine, min_support=3).diagnose("ep-2", Symptom(
        kind="deviation", node=PlanNode(id="n1", operator=OP), operation=OP,
        breach={"channel": "Fx", "sample": 20, "amount": 30.0}, window=w, sensors={}))
    assert d.confirmed and d.needs_operator and "fewer than 3" in d.reason
