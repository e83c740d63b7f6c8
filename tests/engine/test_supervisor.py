"""The supervisor on the real KB, the real CLIPS engine and the simulated cell (PyBullet DIRECT).

Each test supervises the Pick-and-Place of Fig. 17 with something provoked in
the cell and checks what an engineer relies on: the failure is detected at
the node where it happened, classified at the taxonomy level the evidence
supports, explained, and recovered with a strategy the KB allows for it (or
escalated up the plan to the operator), with the journal telling the story.
"""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from engine.clips import Engine
from engine.journal import Journal, explain_event
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.plans import builtin_plan_path
from engine.supervisor.harness import SimHarness
from engine.tutor import ScriptedOperator

CLEAR_ANSWERS = """\
answers:
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
"""


@pytest.fixture(scope="module")
def cell():
    with SimHarness(seed=5) as h:
        yield h




def _run(kb, plan, cell, bands, tmp_path, *, provoke=(), faults=(), operator=None, engine=None, **options):
    engine = engine or Engine(kb)
    cell.arm(list(provoke), list(faults))
    cell.reset(plan, seed=5)   # the run does not depend on the tests before it
    journal = Journal(tmp_path / "journal.db")
    sup = Supervisor(kb, engine, journal=journal, port=cell.new_port(plan), before_node=cell.before_node,
                     bands=bands, operator=operator, seed=5, **options)
    report = sup.run_plan(plan)
    journal.close()
    return report, tmp_path / "journal.db"


def test_bands_cover_every_monitored_motion_of_the_plan(kb, plan, bands):
    profiles = {kb.operators[n.operator].profile for n in plan.walk() if n.is_primitive} - {None}
    assert profiles <= set(bands)
    for band in bands.values():
        assert band.n_runs >= 8 and (band.high > band.low).all()


def test_plan_runs_clean_without_provoked_errors(kb, plan, cell, bands, tmp_path):
    report, path = _run(kb, plan, cell, bands, tmp_path)
    # a deviation diagnosis does not confirm (sensor noise just past the band) may happen;
    # nothing else may: no failure is recovered, escalated or asked about
    assert report.status in ("succeeded", "recovered")
    assert all(f.outcome == "not-confirmed" for f in report.failures), [f.to_dict() for f in report.failures]
    assert set(report.states.values()) <= {"succeeded", "recovered"}
    assert report.states["pick-and-place"] in ("succeeded", "recovered")
    with Journal(path) as j:
        kinds = [e["kind"] for e in j.events()]
    assert kinds.count("node-dispatched") >= sum(1 for _ in plan.walk())
    assert "replan-request" not in kinds and "operator-question" not in kinds
    # the concurrent stage: the feeder presents the next part while the robot transfers
    assert report.states["feed-next-part"] == "succeeded"


def test_part_slipping_in_transfer_is_part_lost_and_repicked(kb, plan, cell, bands, tmp_path):
    report, path = _run(kb, plan, cell, bands, tmp_path, provoke=[("slippage", "transfer")])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert real, "the slip was not detected"
    f = real[0]
    assert f.node == "transfer"
    # the gripper closed on nothing while the world model held the part: a hand rule says part lost
    assert f.diagnosis["failure"] == "part-lost" and f.diagnosis["source"] == "hand"
    # found by the band, by the intended effect after the transfer, or - when a noise breach
    # made the transfer retry after the slip - by its precondition (holding) before the retry
    assert f.diagnosis["levels"][0] == "deviation detected" or f.kind in ("effect", "precondition")
    # the KB's recovery for a lost part, run as a supervised sub-plan, then the place starts over
    assert f.recoveries[0]["strategy"] == "repick-from-feeder"
    assert f.outcome == "recovered" and report.status == "recovered"
    assert report.states["pick-and-place"] in ("succeeded", "recovered")
    with Journal(path) as j:
        assert any(e["kind"] == "restart" for e in j.events())


def test_stopped_object_in_approach_is_detected_classified_and_cleared(kb, plan, cell, bands, tmp_path):
    # No learned rules: the evidence supports only "approach-ungrasp failure"; the operator
    # (an answers file) classifies it and, when asked by retract-ask-operator, clears the cell.
    answers = ScriptedOperator.parse("""
answers:
  - when: {kind: classify}
    classification: [obstruction]
    explanation: unexpected-stopped-object
  - {when: {kind: clear}, confirm: true}
""", kb=kb)
    report, path = _run(kb, plan, cell, bands, tmp_path, operator=answers,
                        provoke=[("object-still", "approach-ungrasp",
                                  {"size": "large", "hardness": "hard", "weight": "high", "at": 0.5})])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert real and real[0].node == "approach-ungrasp"
    f = real[0]
    assert f.kind == "deviation" and f.detection.get("sample") is not None
    assert f.diagnosis["family"] == "execution-failure"
    strategies = {r["strategy"] for r in f.recoveries}
    allowed = set(kb.operators["approach-ungrasp"].recovery)
    assert strategies and strategies <= allowed
    assert f.outcome in ("recovered", "escalated")
    if f.operator and f.operator.get("classification"):
        assert f.diagnosis["source"] == "operator"


def test_wrong_tool_is_found_by_the_tool_sensor_and_exchanged(kb, plan, cell, bands, tmp_path):
    report, _ = _run(kb, plan, cell, bands, tmp_path, provoke=[("wrong-tool", "move-to-feeder")])
    wrong = [f for f in report.failures if f.diagnosis["failure"] == "wrong-tool-attached"]
    assert wrong, [f.to_dict() for f in report.failures]
    # a hand rule from the discrete tool sensor, not a guess from the force trace
    assert wrong[0].diagnosis["source"] == "hand" and wrong[0].diagnosis["family"] == "external-exception"
    # the primitive has no tool exchange among its strategies: the operation above it (pick) does
    assert wrong[0].escalated_from is not None
    assert "exchange-tool" in [r["strategy"] for r in wrong[0].recoveries]
    assert report.status == "recovered"
    assert cell.sim.tool_on_wrist == "gripper-1"


@pytest.mark.parametrize("at", ["pick", "move-to-feeder"])
def test_wrong_tool_is_found_before_the_robot_grasps_and_nothing_is_hit(kb, plan, cell, bands, tmp_path, at):
    """Paper V-B-1 and Fig. 1: one discrete sensor tells a wrong tool, and discrete
    monitoring checks it before the node runs, so the robot never moves in with it."""
    import sqlite3

    report, path = _run(kb, plan, cell, bands, tmp_path, provoke=[("wrong-tool", at)])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert real, [f.to_dict() for f in report.failures]
    first = real[0]
    # found by the precondition check of the first node that uses the tool
    assert first.kind == "precondition"
    assert (first.escalated_from or first.node) == ("pick" if at == "pick" else "approach-grasp")
    assert first.diagnosis["failure"] == "wrong-tool-attached" and first.diagnosis["source"] == "hand"
    assert first.diagnosis["family"] == "external-exception"
    assert [r["strategy"] for r in first.recoveries if r["strategy"]] == ["exchange-tool"]
    assert first.recoveries[-1]["outcome"] == "sub-plan done"
    # then the pick runs with the right tool: no other failure, no collision, no band breach
    assert len(real) == 1, [f.to_dict() for f in real]
    assert report.status == "recovered" and cell.sim.tool_on_wrist == "gripper-1"
    with sqlite3.connect(path) as conn:
        collisions = [r[0] for r in conn.execute("SELECT failure FROM diagnoses")
                      if r[0] and kb.taxonomy.is_a(r[0], "collision")]
        breaches = conn.execute("SELECT node FROM deviations WHERE node LIKE 'approach-grasp%'").fetchall()
    assert not collisions and not breaches


def test_missing_part_is_found_before_the_approach_and_the_feeder_asked_for_one(kb, plan, cell, bands, tmp_path):
    report, _ = _run(kb, plan, cell, bands, tmp_path, provoke=[("missing-part", "pick")])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert len(real) == 1, [f.to_dict() for f in real]
    f = real[0]
    assert f.kind == "precondition" and (f.escalated_from or f.node) == "approach-grasp"
    assert f.diagnosis["failure"] == "part-missing" and f.diagnosis["source"] == "hand"
    assert [r["strategy"] for r in f.recoveries if r["strategy"]] == ["wait-for-feeder"]
    assert report.status == "recovered" and report.states["grasp"] in ("succeeded", "recovered")


def test_missing_jig_is_found_before_the_approach_to_it(kb, plan, cell, bands, tmp_path):
    engine = Engine(kb)
    cell.arm([], [])
    cell.reset(plan, seed=5)
    cell.sim.jig_present = False     # the trainer takes the jig away before the run
    journal = Journal(tmp_path / "journal.db")
    sup = Supervisor(kb, engine, journal=journal, port=cell.new_port(plan), before_node=cell.before_node,
                     bands=bands, seed=5)
    report = sup.run_plan(plan)
    journal.close()
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    first = real[0]
    assert first.kind == "precondition"
    assert (first.escalated_from or first.node) == "place"
    assert first.diagnosis["failure"] == "jig-missing" and first.diagnosis["source"] == "hand"
    # the part never went down to where the jig should be
    assert report.states["transfer"] == "pending" and report.states["approach-ungrasp"] == "pending"
    assert report.status == "escalated"


def test_system_fault_is_not_a_collision_and_escalates_to_the_top(kb, plan, cell, bands, tmp_path):
    report, path = _run(kb, plan, cell, bands, tmp_path, faults=[("ft-dropout", "approach-ungrasp")])
    assert report.status == "escalated"
    f = [f for f in report.failures if f.outcome == "escalated"][0]
    assert f.escalated_from == "approach-ungrasp"
    assert f.diagnosis["family"] == "system-fault"
    assert f.diagnosis["failure"] == "ft-dropout"
    assert not any("collision" in level for level in f.diagnosis["levels"])
    # the failure climbed the plan: primitive -> operation -> task -> the operator
    with Journal(path) as j:
        ev = j.events()
    climbed = [e["node"] for e in ev if e["kind"] == "escalated"]
    assert climbed == ["place", "pick-and-place"]
    assert [e["kind"] for e in ev].count("replan-request") == 1
    assert report.escalation["request"] == "replan-or-reschedule"
    # every node above the failed one is escalated; the nominal plan itself is unchanged
    assert report.states["approach-ungrasp"] == report.states["place"] == "escalated"
    assert [n.id for n in plan.walk()] == [n.id for n in load_plan(builtin_plan_path(), kb=kb).walk()]


def test_peg_in_hole_plan_runs_clean(kb, tmp_path):
    # The Mate with a Peg-into-Hole primitive; no bands (its motions are not the pick-and-place's).
    peg = load_plan(builtin_plan_path("peg-in-hole"), kb=kb)
    with SimHarness(seed=2) as h:
        engine = Engine(kb)
        h.arm()
        h.reset(peg)
        report = Supervisor(kb, engine, port=h.new_port(peg), before_node=h.before_node).run_plan(peg)
        assert report.status == "succeeded", [f.to_dict() for f in report.failures]
        assert ("mated", "peg-1", "base-1") in Supervisor(kb, engine, port=h.port).world.literals()
        assert report.states["peg-into-hole"] == "succeeded"


def test_controller_not_answering_is_a_controller_fault(kb, plan, cell, bands, tmp_path):
    report, _ = _run(kb, plan, cell, bands, tmp_path, faults=[("controller-not-answering", "transfer")])
    f = report.failures[-1]
    assert f.diagnosis["failure"] in ("controller-not-answering", "connection-lost"), [x.to_dict() for x in report.failures]
    assert f.diagnosis["family"] == "system-fault" and report.status == "escalated"


def test_journal_answers_explain_event_on_the_command_line(kb, plan, cell, bands, tmp_path):
    report, path = _run(kb, plan, cell, bands, tmp_path, provoke=[("slippage", "transfer")])
    f = [f for f in report.failures if f.outcome != "not-confirmed"][0]
    ex = explain_event(path, f.event)
    assert ex["diagnosis"]["failure"] == "part-lost"
    # the hand rule that concluded part-lost: after the transfer (intended effect) or, when a
    # noise breach made the transfer retry, before it (precondition holding not met)
    rules = [c["rule"] for c in ex["classification"] if c["rule"] in ("diag-part-lost", "diag-part-lost-before-node")]
    assert rules, ex["classification"]
    assert ex["recovery"][0]["strategy"] == "repick-from-feeder"
    r = subprocess.run([sys.executable, "-m", "engine", "explain", "--event", str(f.event), "--journal", str(path)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "part lost" in r.stdout and "repick-from-feeder" in r.stdout and rules[0] in r.stdout


def test_collision_of_unknown_motion_is_retracted_waited_out_and_retried(kb, plan, cell, bands, tmp_path):
    # The paper's list: a collision with a moving object -> retract, wait, retry. The learned
    # rules say "front collision"; the hold after the stop sees a steady push, like a still
    # object's, but backed away from, the object follows the robot (the probe): a moving
    # object. The retry comes first; the object has passed by then and the transfer goes through.
    report, _ = _run(kb, plan, cell, bands, tmp_path, operator=ScriptedOperator.parse(CLEAR_ANSWERS, kb=kb),
                     provoke=[("object-moving", "transfer",
                               {"size": "large", "hardness": "soft", "weight": "low", "body": "tool",
                                "side": "right", "speed": 0.3, "at": 0.5})])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert real and real[0].node == "transfer", [f.to_dict() for f in report.failures]
    f = real[0]
    assert "collision" in kb.taxonomy.path(f.diagnosis["failure"])
    assert f.diagnosis["source"] == "learned" and not f.operator   # the rules classified it
    assert f.diagnosis["causes"][0]["nodes"][0] == "unexpected-moving-object", f.diagnosis["contact"]
    assert f.diagnosis["contact"]["probe"] == "moving"
    first = f.recoveries[0]
    assert (first["strategy"], first["source"]) == ("retract-wait-retry", "rule")
    assert "retract-ask-operator" in [a["strategy"] for a in first["alternatives"]]
    assert f.outcome == "recovered", [(g.node, g.diagnosis.get("failure"), g.outcome, [r["strategy"] for r in g.recoveries]) for g in report.failures]
    assert report.states["transfer"] == "recovered" and report.status == "recovered", report.states


def test_collision_the_operator_says_was_a_stopped_object_asks_to_clear_the_cell(kb, plan, cell, bands, tmp_path):
    # The operator's cause is evidence the causal ranking is not: no wait-and-retry. A high
    # min_support sends the classification to the operator.
    answers = ScriptedOperator.parse("""
answers:
  - when: {kind: classify}
    classification: [front-collision]
    explanation: unexpected-stopped-object
  - {when: {kind: clear}, confirm: true}
""", kb=kb)
    report, _ = _run(kb, plan, cell, bands, tmp_path, operator=answers,
                     provoke=[("object-moving", "transfer",
                               {"size": "large", "hardness": "soft", "weight": "low", "body": "tool",
                                "side": "right", "speed": 0.3, "at": 0.5})], min_support=1000.0)
    f = [f for f in report.failures if f.outcome != "not-confirmed"][0]
    assert f.node == "transfer" and f.diagnosis["source"] == "operator"
    assert f.operator["explanation"] == "unexpected-stopped-object" and not f.operator["recovery"]
    assert [(r["strategy"], r["source"]) for r in f.recoveries] == [("retract-ask-operator", "rule")]
    # no wait-and-retry first: it is left only as the fallback once the cell was cleared
    assert [(a["priority"], a["rule"]) for a in f.recoveries[0]["alternatives"]
            if a["strategy"] == "retract-wait-retry"] == [(40, "rec-retract-wait-retry-after-clearing")]
    assert f.outcome == "recovered"


def test_second_collision_after_the_retry_falls_through_to_asking_the_operator(kb):
    """The node's second recovery attempt skips the retry already spent (Recoverer, real rules)."""
    from engine.plans import PlanNode
    from engine.supervisor.recovery import Recoverer
    engine = Engine(kb)
    engine.assert_fact("plan-node", id="transfer", operator="transfer", state="running")
    engine.assert_fact("deviation", episode="e1", node="transfer", operation="transfer",
                       channel="Fz", sample=31, amount=20.0)
    engine.assert_fact("diagnosis", episode="e1", failure="front-collision", level=3, source="operator")
    engine.run()
    node = PlanNode(id="transfer", operator="transfer", operands={}, level=2)
    rec = Recoverer(kb, engine)
    assert rec.propose("e1", node, ["front-collision"]).chosen.strategy == "retract-wait-retry"
    again = rec.propose("e1", node, ["front-collision"], tried=["retract-wait-retry"])
    assert again.chosen.strategy == "retract-ask-operator" and not again.alternatives


@pytest.mark.parametrize("provoke,judged,cause", [
    # a heavy object standing under the fingers, met head-on: a steady push back along the motion
    (("object-still", "approach-grasp", {"size": "small", "hardness": "soft", "weight": "high", "at": 0.5}),
     "still", "unexpected-stopped-object"),
    # a heavy object pushed into the gripper from its left while it comes down: the push is sideways
    (("object-moving", "approach-grasp", {"size": "large", "hardness": "hard", "weight": "high", "body": "tool",
                                          "side": "left", "speed": 0.3, "at": 0.5}),
     "moving", "unexpected-moving-object"),
    # a small light object swept into the tool from its right during the transfer, nearly along
    # the motion: it pushes back as steadily as a still one would, but backed away from (the
    # probe after the hold) it follows the robot and keeps its push
    (("object-moving", "transfer", {"size": "small", "hardness": "hard", "weight": "low", "body": "tool",
                                    "side": "right", "speed": 0.56, "at": 0.54}),
     "moving", "unexpected-moving-object"),
])
def test_the_hold_after_the_stop_tells_a_moving_object_from_a_still_one(kb, plan, cell, bands, tmp_path,
                                                                        provoke, judged, cause):
    report, path = _run(kb, plan, cell, bands, tmp_path, operator=ScriptedOperator.parse(CLEAR_ANSWERS, kb=kb),
                        provoke=[provoke])
    f = next(f for f in report.failures if f.node == provoke[1] or f.escalated_from == provoke[1])
    ex = explain_event(path, f.event)
    # the judgement is journalled with the diagnosis and is the evidence of the best chain
    assert ex["diagnosis"]["contact"]["force"] > 15.0, ex["diagnosis"]["contact"]
    # the probe after a hold that saw a still object (backed off, held again) is journalled with it
    assert ex["diagnosis"]["contact"].get("probe", judged) == judged, ex["diagnosis"]["contact"]
    first = ex["causes"][0]
    assert first["nodes"][0] == cause, ex["diagnosis"]["contact"]
    assert first["links"][0]["status"] == "supported" and f"contact-motion={judged}" in first["links"][0]["evidence"]


def test_a_hard_push_gone_once_the_arm_holds_still_is_a_moving_object():
    """A push strong enough to stop the move, with nothing touching the arm held still after
    it: a still object would still be there, so the object went on (it passed, or knocked the
    part out of the fingers). A weak touch that is gone stays 'no contact'."""
    from engine.supervisor.monitor import GONE_N, object_motion
    down = np.array([0.0, 0.0, 1.0])
    t = np.zeros((30, 6))
    t[:, 2] = 3.0                          # the rest reading, taken off
    t[9:12, 2] = 3.0 + GONE_N + 20.0       # the push at the stop, gone by the hold
    judged, info = object_motion(t, 8, down)
    assert (judged, info["gone"]) == ("moving", True) and info["stop_force"] == GONE_N + 20.0
    t[9:12, 2] = 3.0 + GONE_N - 10.0       # too weak to be sure what it was
    judged, info = object_motion(t, 8, down)
    assert judged == "none" and "gone" not in info


def test_a_still_object_shown_by_the_hold_and_the_probe_is_cleared_before_any_retry(kb, plan, cell, bands,
                                                                                    tmp_path):
    # Held still after the stop, then backed off: the push stayed behind. That is evidence
    # of a still object, not the causal ranking's guess: the operator clears the cell first,
    # and a retry after a wait is left only as the fallback.
    from engine.supervisor.recovery import STILL_BY_PROBE
    report, path = _run(kb, plan, cell, bands, tmp_path, operator=ScriptedOperator.parse(CLEAR_ANSWERS, kb=kb),
                        provoke=[("object-still", "approach-grasp",
                                  {"size": "large", "hardness": "soft", "weight": "high", "at": 0.65})])
    f = next(f for f in report.failures if f.node == "approach-grasp" and f.outcome != "not-confirmed")
    assert f.diagnosis["contact"].get("probe") == "still", f.diagnosis["contact"]
    assert f.diagnosis["causes"][0]["nodes"][0] == "unexpected-stopped-object"
    first = f.recoveries[0]
    assert first["strategy"] == "retract-ask-operator", f.recoveries
    fallback = [a for a in first["alternatives"] if a["strategy"] == "retract-wait-retry"]
    assert [(a["priority"], a["rule"]) for a in fallback] == [(40, "rec-retract-wait-retry-after-clearing")]
    assert STILL_BY_PROBE in json.dumps(explain_event(path, f.event), default=str)
    assert f.outcome == "recovered"
