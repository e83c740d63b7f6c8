"""Recovery strategies run end to end on the simulated cell: the regrasp of Fig. 3 in the
positioning device (and its honest failure), and the empty feeder (wait, then ask).

The CLI runs (``cellsup run ... --provoke KIND@NODE``) are what a user types; the Python
runs are the same supervision with a hand in the cell (the trainer taking the part away)
or a look at the simulated part that the command line cannot give.
"""
from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pybullet as pb
import pytest

from engine.clips import Engine
from engine.journal import Journal
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness

PLAN = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"
ENV = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
#: a large, hard, firmly held object under the part in the approach to the jig: the part
#: is pushed up and tilted in the fingers (part moved)
TILTING = ("object-still", "approach-ungrasp", {"size": "large", "hardness": "hard", "weight": "high", "at": 0.5})
REFILL_ANSWERS = "answers:\n  - {when: {kind: clear}, confirm: true}\n"


def _cli(tmp_path, *args):
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--nominal-runs", "6",
                          "--journal", str(tmp_path / "j.db"), "--json", *args],
                         capture_output=True, text=True, timeout=180, cwd=tmp_path, env=ENV)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "Traceback" not in res.stderr
    with Journal(tmp_path / "j.db") as j:
        events = j.events()
    return json.loads(res.stdout), events




@pytest.fixture(scope="module")
def plan(kb):
    return load_plan(PLAN, kb=kb)


@pytest.fixture(scope="module")
def cell():
    with SimHarness(seed=0) as h:
        yield h


# nominal training runs for the bands fixture (tests/engine/conftest.py)
NOMINAL_RUNS = 6


def _supervise(kb, plan, cell, bands, tmp_path, provoke, *, before=None, operator=None, observer=None,
               seed=0):
    cell.arm([provoke], [])
    cell.reset(plan, seed=seed)   # the run does not depend on the tests before it
    journal = Journal(tmp_path / "journal.db")

    def before_node(node, attempt):
        cell.before_node(node, attempt)
        if before is not None:
            before(node, attempt)

    sup = Supervisor(kb, Engine(kb), journal=journal, port=cell.new_port(plan), before_node=before_node,
                     bands=bands, operator=operator, seed=0, observer=observer)
    report = sup.run_plan(plan)
    events = journal.events()
    journal.close()
    return report, events


def _part_moved(kb, f) -> bool:
    names = [f.get("failure")] + list(f.get("also") or [])
    return any(n in kb.taxonomy and kb.taxonomy.is_a(n, "part-moved") for n in names if n)


# ---------------------------------------------------------------- Fig. 3 regrasp

def test_tilted_part_is_regrasped_in_the_positioning_device_and_placed(kb, plan, cell, bands, tmp_path):
    sim = cell.sim
    seen = {}

    def observer(kind, text, data):
        if kind == "deviation" and data.get("node") == "approach-ungrasp" and "tilt" not in seen:
            seen["tilt"] = sim.part_in_gripper()[1]

    report, events = _supervise(kb, plan, cell, bands, tmp_path, TILTING, observer=observer)
    # the part was really tilted in the fingers when the approach to the jig was stopped
    assert seen.get("tilt", 0.0) > 0.05, seen
    f = [f for f in report.failures if f.outcome != "not-confirmed"][0]
    assert f.node == "approach-ungrasp" and f.kind == "deviation"
    assert _part_moved(kb, f.diagnosis), f.diagnosis
    assert [r["strategy"] for r in f.recoveries] == ["regrasp-after-calibration"]
    assert f.recoveries[0]["outcome"] == "sub-plan done" and f.outcome == "recovered"
    assert report.status == "recovered"
    assert report.states["approach-ungrasp"] == "recovered" and report.states["place"] == "recovered"
    # the calibration touched the part's top where a seated part's top is
    cal = [e["data"] for e in events if e["kind"] == "calibration"]
    assert len(cal) == 1 and cal[0]["touched"] and cal[0]["seated"] and abs(cal[0]["dz"]) <= 0.004, cal
    # and the part ends flat in the jig's pocket
    pos, orn = pb.getBasePositionAndOrientation(sim.part, physicsClientId=sim.client)
    assert math.dist(pos[:2], (0.55, 0.0)) < 0.005 and abs(pos[2] - 0.129) < 0.003, pos
    assert max(abs(a) for a in pb.getEulerFromQuaternion(orn)[:2]) < 0.03


def test_cli_regrasp_after_calibration_recovers_and_the_journal_shows_the_sub_plan(kb, tmp_path):
    # seed 5: the still object moves the part in the fingers (at the default seed it knocks the
    # part out of them: part lost, a new part is taken instead)
    report, events = _cli(tmp_path, "--provoke", "object-still@approach-ungrasp", "--seed", "5")
    real = [f for f in report["failures"] if f["outcome"] != "not-confirmed"]
    assert len(real) == 1, real
    f = real[0]
    assert f["node"] == "approach-ungrasp" and f["classification"][0] == "deviation detected"
    assert _part_moved(kb, f), f
    rec = f["recoveries"][0]
    assert rec["strategy"] == "regrasp-after-calibration" and rec["outcome"] == "sub-plan done"
    assert f["outcome"] == "recovered" and report["status"] == "recovered"
    assert report["states"]["approach-ungrasp"] == "recovered"
    # the sub-plan: back off, carry the part to the device, put it down, calibrate, regrasp
    ops = [re.fullmatch(r"approach-ungrasp~regrasp-after-calibration\d+-\d+-(.+)", s).group(1) for s in rec["steps"]]
    assert ops == ["depart", "transfer", "approach-ungrasp", "ungrasp", "depart",
                   "calibrate-position", "approach-grasp", "grasp", "depart"], rec["steps"]
    dispatched = [e["node"] for e in events if e["kind"] == "node-dispatched"]
    assert all(s in dispatched for s in rec["steps"])
    done = {e["node"] for e in events if e["kind"] == "node-state" and e["data"].get("state") == "succeeded"}
    assert set(rec["steps"]) <= done
    # the interrupted operation resumed after the regrasp and finished
    i = dispatched.index(rec["steps"][-1])
    assert "approach-ungrasp" in dispatched[i:] and "ungrasp" in dispatched[i:]


def test_a_new_part_is_taken_when_the_part_is_gone_from_the_positioning_device(kb, plan, cell, bands, tmp_path):
    sim = cell.sim

    def knock_away(node, attempt):
        # the part falls off the device, out of reach, before its position is calibrated
        if node.operator == "calibrate-position":
            pb.resetBasePositionAndOrientation(sim.part, (3.0, 3.0, 0.5), (0, 0, 0, 1), physicsClientId=sim.client)

    report, events = _supervise(kb, plan, cell, bands, tmp_path, TILTING, before=knock_away)
    cal = [e["data"] for e in events if e["kind"] == "calibration"]
    assert cal and not cal[0]["touched"] and not cal[0]["seated"], cal
    f = [f for f in report.failures if f.node in ("approach-ungrasp", "place", "pick-and-place")
         and f.recoveries][0]
    first = f.recoveries[0]
    assert first["strategy"] == "regrasp-after-calibration" and first["outcome"] == "sub-plan failed"
    assert first["failed_step"].endswith("calibrate-position")
    # the part could not be put right: the failure goes up to place, which takes a new part
    last = f.recoveries[-1]
    assert (last["node"], last["strategy"], last["outcome"]) == ("place", "repick-from-feeder", "sub-plan done"), \
        f.recoveries
    assert f.outcome == "recovered" and report.status == "recovered"
    assert report.escalation is None
    # place started over with the new part, and this time it was placed
    assert report.states["approach-ungrasp"] == "succeeded" and report.states["ungrasp"] == "succeeded"
    # a strategy whose sub-plan failed below is not tried again above
    assert [r["strategy"] for r in f.recoveries].count("regrasp-after-calibration") == 1, f.recoveries


# ---------------------------------------------------------------- empty feeder

def test_cli_empty_feeder_waits_then_the_operator_refills_it(tmp_path):
    (tmp_path / "answers.yaml").write_text(REFILL_ANSWERS)
    report, events = _cli(tmp_path, "--provoke", "feeder-empty@approach-grasp", "--operator", "answers.yaml")
    real = [f for f in report["failures"] if f["outcome"] != "not-confirmed"]
    first = real[0]
    assert first["failure"] == "feeder-empty" and first["source"] == "hand"
    assert first["escalated_from"] == "approach-grasp"
    strategies = [(r["node"], r["strategy"], r["outcome"]) for r in first["recoveries"]]
    # the bounded wait at the pick found no part; then the operator was asked to refill
    assert ("pick", "wait-for-feeder", "sub-plan failed") in strategies, strategies
    assert strategies[-1][1:] == ("ask-operator", "sub-plan done"), strategies
    assert first["outcome"] == "recovered" and report["status"] == "recovered"
    asked = [r for r in first["requests"] if r["kind"] == "clear"]
    assert asked and "refill" in asked[0]["reason"] and asked[0]["confirmed"]
    assert not [e for e in events if e["kind"] == "replan-request"]
    # the wait was bounded, in simulated time, and in vain
    waits = [e["data"] for e in events if e["kind"] == "device-wait"]
    assert waits and waits[0]["waited_s"] == pytest.approx(3.0, abs=0.05) and not waits[0]["ok"]
    assert report["states"]["grasp"] in ("succeeded", "recovered")
    assert report["states"]["pick-and-place"] == "recovered"


def test_cli_empty_feeder_with_no_operator_escalates_with_a_replan_request(tmp_path):
    report, events = _cli(tmp_path, "--provoke", "feeder-empty@pick")
    assert report["status"] == "escalated"
    assert report["escalation"]["request"] == "replan-or-reschedule"
    assert report["escalation"]["failure"] == "feeder-empty"
    first = [f for f in report["failures"] if f["outcome"] != "not-confirmed"][0]
    tried = [r["strategy"] for r in first["recoveries"] if r["strategy"]]
    assert tried[:2] == ["wait-for-feeder", "ask-operator"], first["recoveries"]
    assert [e for e in events if e["kind"] == "replan-request"]
    # nothing was picked: the robot never went down to an empty feeder
    assert report["states"]["grasp"] == "pending"


def test_empty_feeder_whose_supply_comes_during_the_wait_is_recovered_by_waiting(kb, plan, cell, bands, tmp_path):
    report, _ = _supervise(kb, plan, cell, bands, tmp_path, ("feeder-empty", "approach-grasp", {"refill_after": 1.0}))
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert len(real) == 1, [f.to_dict() for f in real]
    f = real[0]
    assert f.diagnosis["failure"] == "feeder-empty"
    assert [(r["strategy"], r["outcome"]) for r in f.recoveries if r["strategy"]] == [("wait-for-feeder", "sub-plan done")]
    assert not f.requests and report.status == "recovered"


@pytest.mark.parametrize("operator, also, marked", [
    ("transfer", [], True),                  # retracted and retried: the part may sit out of place
    ("transfer", ["part-moved"], False),     # regrasped: the part is put right
    ("approach-grasp", [], False)])          # nothing carried
def test_a_collision_recovered_without_a_part_strategy_marks_the_held_part_unsure(kb, operator, also, marked):
    """Recovery choice on the real rules: a collision while the part is carried, put right by a
    strategy that does not measure or replace the part, leaves its position in doubt."""
    from engine.plans import PlanNode
    from engine.supervisor.diagnoser import Diagnosis
    from engine.supervisor.monitor import Symptom
    from engine.supervisor.recovery import Failure, Recoverer
    from engine.supervisor.reports import FailureReport
    from engine.supervisor.world import WorldModel

    engine = Engine(kb)
    world = WorldModel(engine)
    world.add([("holding", "robot-1", "part-1")] if operator != "approach-grasp" else [])
    node = PlanNode(id=operator, operator=operator, operands={}, level=2)
    engine.assert_fact("plan-node", id=operator, operator=operator, state="running")
    engine.assert_fact("deviation", episode="e1", node=operator, operation=operator, channel="Fz", sample=30,
                       amount=20.0)
    for name in ["collision-in-tool"] + also:
        engine.assert_fact("diagnosis", episode="e1", failure=name, level=int(kb.taxonomy[name].level), source="hand")
    engine.run()
    d = Diagnosis(episode="e1", node=operator, operation=operator, failure="collision-in-tool", also=list(also))
    failure = Failure(Symptom(kind="deviation", node=node, operation=operator), d,
                      FailureReport("e1", operator, operator, "deviation", 1, None, {}), "e1")
    choice = Recoverer(kb, engine).choose(node, failure, [])
    assert choice.chosen is not None
    assert world.holds(("part-position-unsure", "part-1")) is marked, choice.chosen
    assert ("part-position" in world.sensors()) is marked
