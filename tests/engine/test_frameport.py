"""The frame port: readings and commands follow the tool on the wrist.

The gripper state used to be read before the tool sensor, from the frame of the
tool the port last knew: the first reading after a tool change was the old
gripper's (open, in the magazine) while the one on the wrist was closed; and a
grip right after an exchange went to the old gripper's frame. Real cell model,
real PyBullet scene (DIRECT); the harness changes the tool as a trainer would.
"""
from __future__ import annotations

import pytest

from engine.plans import PlanNode, load_plan
from engine.plans import builtin_plan_path
from engine.supervisor.harness import SimHarness
from kb.loader import load_kb


@pytest.fixture(scope="module")
def harness():
    kb = load_kb()
    plan = load_plan(builtin_plan_path(), kb=kb)
    with SimHarness(seed=0) as h:
        h.plan = plan
        yield h


def test_gripper_state_is_read_from_the_tool_on_the_wrist(harness):
    harness.reset(harness.plan)
    port = harness.new_port(harness.plan)
    assert port.sensors()["tool-attached"] == "gripper-1"
    harness.sim.put_on_wrist("gripper-2")          # a wrong tool, put there behind the port's back
    harness.frames.call("gripper_2", "grip", "close")
    first = port.sensors()
    assert first["tool-attached"] == "gripper-2"
    assert first["gripper-state"] == harness.sim.discrete("gripper-state") == "closed"


def test_a_grip_after_a_tool_exchange_goes_to_the_new_tool(harness):
    harness.reset(harness.plan)
    port = harness.new_port(harness.plan)
    port.sensors()
    ex = port.execute(PlanNode(id="x", operator="exchange-tool", operands={"new": "gripper-3"}), None, None)
    assert ex.ok and harness.sim.discrete("tool-attached") == "gripper-3"
    # no sensor reading in between: the command must still reach the tool on the wrist
    grip = port.execute(PlanNode(id="g", operator="grasp"), None, None)
    assert grip.ok and harness.sim.discrete("gripper-state") in ("closed", "clamping")
    assert port.sensors()["gripper-state"] == harness.sim.discrete("gripper-state")


def test_only_the_harness_reaches_into_the_simulator():
    # The supervisor reaches the cell through frames only; swapping the simulator for a real
    # controller must not touch it. Read from the source: which modules import cell.sim.
    import ast
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "engine" / "supervisor"
    users = set()
    for path in folder.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            if any(n == "cell.sim" or n.startswith("cell.sim.") for n in names):
                users.add(path.name)
    assert users == {"harness.py"}


def test_a_second_run_on_one_port_starts_without_the_first_runs_poses(harness):
    # A Supervisor run twice on the same port backed off to the previous run's
    # motion start poses (and used its calibrations): run_plan now starts the
    # port afresh.
    from engine.clips import Engine
    from engine.supervisor.dispatcher import Supervisor

    kb = load_kb()
    harness.arm([], [])
    harness.reset(harness.plan, seed=3)
    port = harness.new_port(harness.plan)
    seen = []

    def before(node, attempt):
        harness.before_node(node, attempt)
        seen.append(dict(port._starts))

    sup = Supervisor(kb, Engine(kb), port=port, before_node=before)
    assert sup.run_plan(harness.plan).status == "succeeded"
    assert port._starts                      # the first run's motions left their start poses
    harness.reset(harness.plan, seed=3)
    seen.clear()
    assert sup.run_plan(harness.plan).status == "succeeded"
    assert seen[0] == {}
