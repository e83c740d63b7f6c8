"""Which values of a slot the loaded constructs can read (Engine.slot_values), and the
diagnosis asserting only the window features some rule reads."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine.clips import Engine
from engine.journal import Journal
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness

ROOT = Path(__file__).resolve().parents[2]
TEMPLATE = "(deftemplate feature (slot episode) (slot name) (slot value))"


def _engine(*constructs: str) -> Engine:
    eng = Engine(record=False)
    eng.build(TEMPLATE)
    for c in constructs:
        eng.build(c)
    return eng


def test_the_names_a_rule_tests_in_and_not_patterns_are_the_values_read():
    eng = _engine('(defrule r "tests the feature name x in a string" '
                  '(feature (episode ?e) (name mean_Fx_1of3) (value ?v&:(< ?v 2.5))) '
                  '(not (feature (episode ?e) (name slope_Fz))) => (printout t ?v crlf))',
                  '(defrule s ?f <- (feature (name hold-push-kept) (value ?k)) => (retract ?f))')
    assert eng.slot_values("feature", "name") == {"mean_Fx_1of3", "slope_Fz", "hold-push-kept"}


@pytest.mark.parametrize("construct", [
    "(defrule r (feature (name ?n) (value ?v)) => (printout t ?n crlf))",        # any name
    "(defrule r (feature (name a|b)) => (printout t x crlf))",                    # a constraint
    "(defrule r (feature (value ?v&:(> ?v 1))) => (printout t ?v crlf))",         # the slot left open
    "(defrule r (go) => (do-for-all-facts ((?f feature)) TRUE (printout t ?f:name crlf)))",  # a query
    "(deffunction count-them () (length$ (find-all-facts ((?f feature)) TRUE)))",
    "(defrule r (go) => (progn$ (?f (get-fact-list)) (printout t ?f crlf)))",     # every fact
])
def test_a_rule_or_function_that_may_read_any_name_gives_none(construct):
    eng = _engine("(deftemplate go (slot x))", construct)
    assert eng.slot_values("feature", "name") is None


def test_the_answer_follows_the_constructs_as_they_change():
    eng = _engine("(defrule r (feature (name a)) => (printout t a crlf))")
    assert eng.slot_values("feature", "name") == {"a"}
    eng.build("(defrule s (feature (name b)) => (printout t b crlf))")
    assert eng.slot_values("feature", "name") == {"a", "b"}
    eng.eval("(undefrule r)")
    assert eng.slot_values("feature", "name") == {"b"}
    eng.build("(defrule t (feature (name ?n)) => (printout t ?n crlf))")
    assert eng.slot_values("feature", "name") is None


def test_a_template_no_construct_mentions_has_no_value_read():
    eng = _engine()
    assert eng.slot_values("feature", "name") == frozenset()


def test_a_diagnosis_asserts_the_features_the_rules_read_and_keeps_them_all(tmp_path, kb):
    """The window's features no loaded rule tests stay out of the fact list (they could
    take part in no match); the diagnosis still reports every feature."""
    plan = load_plan(ROOT / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    harness = SimHarness(seed=5)
    engine = Engine(kb)
    asserted: list[set[str]] = []
    original = engine.assert_facts

    def spy(facts):
        facts = list(facts)
        asserted.append({s["name"] for t, s in facts if t == "feature"})
        return original(facts)
    engine.assert_facts = spy
    try:
        harness.arm([("object-still", "transfer", {"size": "large", "hardness": "hard", "at": 0.5})])
        harness.reset(plan)
        with Journal(tmp_path / "j.db") as journal:
            sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan),
                             before_node=harness.before_node, max_retries=1, seed=0)
            diagnose, diagnoses = sup.diagnoser.diagnose, []
            sup.diagnoser.diagnose = lambda *a: diagnoses.append(diagnose(*a)) or diagnoses[-1]
            sup.run_plan(plan)
    finally:
        harness.close()
    read = engine.slot_values("feature", "name")
    assert read and "mean_Fx_1of3" in read
    features = [set(d.features) for d in diagnoses if d.features]
    assert features, "a deviation with a feature window was diagnosed"
    sent = [a for a in asserted if a]
    assert sent and all(a <= read for a in sent)
    # the report keeps the whole window's features, read or not
    assert any(f - read for f in features)
