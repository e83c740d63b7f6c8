"""The world model: what one plan run leaves in the engine is gone at the next.

One engine supervises run after run (``cellsup demo`` does eight). After each run the
facts the supervisor owns are counted: a run after failures, recoveries and an
escalation must leave exactly what the same run leaves on a fresh engine.
"""
from __future__ import annotations

import collections


from engine.clips import Engine
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.demo import DEMO_ANSWERS
from engine.plans import builtin_plan_path
from engine.supervisor.harness import SimHarness
from engine.tutor import ScriptedOperator
from engine.supervisor.world import WorldModel

KB_TEMPLATES = {"taxonomy-node", "taxonomy-attribute", "causal-link"}




def _counts(engine) -> dict[str, int]:
    return dict(collections.Counter(f["__template"] for f in engine.facts() if f["__template"] not in KB_TEMPLATES))


def _run(kb, engine, harness, plan, provs=(), faults=()):
    harness.arm(list(provs), list(faults))
    harness.reset(plan, seed=0)
    sup = Supervisor(kb, engine, port=harness.new_port(plan), before_node=harness.before_node,
                     operator=ScriptedOperator.parse(DEMO_ANSWERS, kb=kb))
    return sup.run_plan(plan)


def test_no_fact_of_a_run_survives_into_the_next(kb):
    plan = load_plan(builtin_plan_path(), kb=kb)
    with SimHarness(seed=0) as harness:
        fresh = Engine(kb)
        assert _run(kb, fresh, harness, plan).status == "succeeded"
        clean = _counts(fresh)
        kb_facts = len(fresh.facts()) - sum(clean.values())

        engine = Engine(kb)
        statuses = []
        for provs, faults in [([("slippage", "transfer", {})], []), ([("wrong-tool", "pick", {})], []),
                              ([], [("ft-dropout", "approach-ungrasp")]), ([("missing-part", "approach-grasp", {})], [])]:
            statuses.append(_run(kb, engine, harness, plan, provs, faults).status)
        assert "escalated" in statuses and "recovered" in statuses   # the runs did fail
        assert _run(kb, engine, harness, plan).status == "succeeded"
        assert _counts(engine) == clean
        assert len(engine.facts()) - sum(clean.values()) == kb_facts


def test_reset_retracts_every_template_the_supervisor_owns(kb):
    engine = Engine(kb)
    world = WorldModel(engine)
    world.add([("holding", "robot-1", "part-1")])
    world.sync_sensors({"gripper-state": "clamping"})
    world.add_node("n1", "transfer", None, 1)
    engine.assert_fact("deviation", episode="e1", node="n1", operation="transfer", kind="sensory")
    engine.assert_fact("feature", episode="e1", name="mean_Fz_1of3", value=1.0)
    before = len(engine.facts())
    world.reset()
    assert _counts(engine) == {} and len(engine.facts()) == before - 5


def test_a_held_part_marked_unsure_until_it_is_let_go_or_grasped_anew(kb):
    """After a collision that no part strategy put right, the held part's position is unsure
    (a world literal, and the derived part-position reading the causal links read)."""
    world = WorldModel(Engine(kb))
    assert world.mark_part_unsure() == []            # nothing held: nothing to doubt
    world.add([("holding", "robot-1", "part-1")])
    assert world.mark_part_unsure() == ["part-1"]
    assert world.holds(("part-position-unsure", "part-1"))
    assert world.sensors().get("part-position") == "unsure"
    world.apply([("at", "robot-1", "fixture-1")], [])            # moving on keeps the doubt
    assert world.holds(("part-position-unsure", "part-1"))
    world.apply([("gripper-empty", "robot-1")], [("holding", "robot-1", "part-1")])   # let go
    assert not world.holds(("part-position-unsure", "part-1"))
    assert "part-position" not in world.sensors()
    world.apply([("holding", "robot-1", "part-1")], [])
    world.mark_part_unsure()
    world.sync_sensors({"gripper-state": "closed"})             # the gripper lost it
    world.follow_gripper(world.sensors())
    assert not world.holds(("part-position-unsure", "part-1"))
