"""Training and tutoring: operator answers become examples, re-learned rules are hot-loaded and take effect.

Real parts throughout: the KB's approach-ungrasp domain, SKIL, the rule export,
the CLIPS engine with the KB's rules, the example store in a SQLite file.
The traces are made by hand here (what is tested is the loop, not the cell):
a nominal profile, and an obstruction-like profile whose Fz climbs.
"""
from __future__ import annotations

import numpy as np

from engine.clips import Engine
from engine.plans import PlanNode
from engine.supervisor.diagnoser import Diagnoser
from engine.supervisor.monitor import Symptom
from engine.tutor import Trainer
from learning.store import ExampleStore

OP = "approach-ungrasp"


# The rules under test are the ones these tests learn or write; the KB's shipped
# kb/learned/ rules would classify the same deviations too (see the kb fixture, tests/conftest.py).
KB_LEARNED_RULES = False


def _window(rng, kind: str) -> np.ndarray:
    w = rng.normal(0.0, 1.0, (15, 6))
    w[:, 2] += 20.0
    if kind == "obstruction":
        w[5:, 2] += np.linspace(40, 300, 10)   # pushing against something
    return w


def _classify(kb, engine, window, episode) -> dict:
    d = Diagnoser(kb, engine).diagnose(episode, Symptom(
        kind="deviation", node=PlanNode(id="n1", operator=OP), operation=OP,
        breach={"channel": "Fz", "sample": 6, "amount": 50.0}, window=window, sensors={"gripper-state": "clamping"}))
    return d


def test_operator_answers_become_examples_and_relearned_rules_take_effect(kb, tmp_path):
    rng = np.random.default_rng(1)
    engine = Engine(kb)
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned", relearn_after=3)
        # Training so far has seen only nominal runs: the rules call everything normal.
        for _ in range(12):
            trainer.add_example(OP, "normal", {"behavior": "normal", "part_status": "ok"},
                                _window(rng, "normal"), None, source="nominal")
        first = trainer.learn(OP)
        assert first["loaded"]
        probe = _window(rng, "obstruction")
        before = _classify(kb, engine, probe, "probe-1")
        assert before.attributes.get("behavior") == "normal" and not before.confirmed

        # The operator classifies three such failures as obstructions; the third answer
        # triggers re-learning, and the new rules are hot-loaded into the same engine.
        answer = {"behavior": "failure", "failure_type": "obstruction"}
        infos = [trainer.add_operator_example(OP, answer, _window(rng, "obstruction"), None, episode=f"e{i}")
                 for i in range(3)]
        assert [i["added"] for i in infos] == [True, True, True]
        assert "relearned" not in infos[0] and infos[2]["relearned"]["loaded"]
        assert infos[2]["relearned"]["n_examples"] == 15
        ops = [e for e in store.examples(OP) if e.source == "operator"]
        assert len(ops) == 3 and ops[0].attributes["failure_type"] == "obstruction"
        assert ops[0].label == "obstruction"  # the domain's label for those attribute values

        after = _classify(kb, engine, probe, "probe-2")
        assert after.confirmed and after.attributes.get("failure_type") == "obstruction"
        assert after.failure == "obstruction" and after.source == "learned"


def test_a_bad_rule_file_leaves_the_old_rules(kb, tmp_path):
    rng = np.random.default_rng(2)
    engine = Engine(kb)
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned")
        for i in range(12):
            kind = "obstruction" if i % 2 else "normal"
            attrs = ({"behavior": "failure", "failure_type": "obstruction", "part_status": "ok"} if i % 2
                     else {"behavior": "normal", "part_status": "ok"})
            trainer.add_example(OP, kind, attrs, _window(rng, kind), None, source="test")
        good = trainer.learn(OP)
        path = tmp_path / "learned" / f"learned-{OP}.clp"
        text = path.read_text()
        rules = {f.name for f in engine.files}
        # a rule on a template nobody defined: CLIPS refuses the file
        result = trainer.install(OP, "(defrule learned-broken (no-such-template (x ?x)) => (assert (y)))\n")
        assert result["loaded"] is False and result["diagnostics"]
        assert path.read_text() == text            # the file on disk is the one still running
        assert {f.name for f in engine.files} == rules
        assert _classify(kb, engine, _window(rng, "obstruction"), "p").failure == "obstruction"
        assert good["loaded"]


def test_learned_rules_fire_only_for_their_operation(kb, tmp_path):
    rng = np.random.default_rng(3)
    engine = Engine(kb)
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned")
        for i in range(12):
            trainer.add_example(OP, "normal", {"behavior": "normal", "part_status": "ok"},
                                _window(rng, "normal"), None, source="test")
        trainer.learn(OP)
    # the same trace in a transfer episode: approach-ungrasp's rules must not classify it
    d = Diagnoser(kb, engine).diagnose("t1", Symptom(
        kind="deviation", node=PlanNode(id="n2", operator="transfer"), operation="transfer",
        breach={"channel": "Fz", "sample": 1, "amount": 50.0}, window=_window(rng, "normal"), sensors={}))
    assert d.classifications == []


def test_learned_conclusion_the_sensors_rule_out_is_withdrawn(kb, tmp_path):
    # The rules learned that this profile is "collision, part lost". With the gripper still
    # clamping a part, every cause of part-lost in causal.yaml is excluded: the diagnosis
    # keeps the collision and drops the lost part (and its recovery, a re-pick).
    rng = np.random.default_rng(4)
    engine = Engine(kb)
    lost = {"behavior": "failure", "part_status": "lost", "failure_type": "collision"}
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned")
        for i in range(12):
            kind = "obstruction" if i % 2 else "normal"
            trainer.add_example(OP, "x", lost if i % 2 else {"behavior": "normal", "part_status": "ok"},
                                _window(rng, kind), None, source="test")
        trainer.learn(OP)
    window = _window(rng, "obstruction")

    def diag(episode, gripper):
        return Diagnoser(kb, engine).diagnose(episode, Symptom(
            kind="deviation", node=PlanNode(id="n1", operator=OP), operation=OP,
            breach={"channel": "Fz", "sample": 6, "amount": 50.0}, window=window,
            sensors={"gripper-state": gripper}))

    held = diag("h1", "clamping")
    assert held.failure == "collision" and "part-lost" not in held.also
    assert "ruled out by the sensors: part-lost" in held.set_aside
    dropped = diag("h2", "closed")
    assert "part-lost" in [dropped.failure] + dropped.also
