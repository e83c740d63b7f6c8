"""The simulated cell's positioning device (Fig. 3), its bounded feeder wait and its
simulated-time controllers, on the real PyBullet scene and the real frames."""
from __future__ import annotations

import math
import time

import pybullet as pb
import pytest

from cell.errors import ControllerTimeout
from cell.sim.geometry import FEEDER_TOP, FEEDERS, PART_HALF, POSITIONING_DEVICE
from engine.plans import PlanNode, load_plan
from engine.plans import builtin_plan_path
from engine.supervisor.harness import SimHarness
from kb.loader import load_kb

NEST = FEEDERS[POSITIONING_DEVICE]


@pytest.fixture(scope="module")
def harness():
    with SimHarness(seed=4) as h:
        yield h


def _part(sim):
    pos, orn = pb.getBasePositionAndOrientation(sim.part, physicsClientId=sim.client)
    roll, pitch, _ = pb.getEulerFromQuaternion(orn)
    return pos, max(abs(roll), abs(pitch))


@pytest.mark.parametrize("dx, dy, tilt", [(0.008, 0.0, 0.25), (-0.006, 0.009, -0.2), (0.0, -0.01, 0.3)])
def test_nest_reseats_a_tilted_off_centre_part_flat_in_its_pocket(harness, dx, dy, tilt):
    sim = harness.sim
    sim.reset()
    # the part let go a few millimetres above the slopes, tilted and off centre
    orn = pb.getQuaternionFromEuler((tilt, tilt / 2, 0.1))
    pb.resetBasePositionAndOrientation(sim.part, (NEST[0] + dx, NEST[1] + dy, FEEDER_TOP + PART_HALF[2] + 0.02),
                                       orn, physicsClientId=sim.client)
    sim.step(480)
    pos, lean = _part(sim)
    assert lean < 0.02, lean                                   # flat on the pocket floor
    assert abs(pos[2] - (FEEDER_TOP + PART_HALF[2])) < 0.002, pos
    assert math.dist(pos[:2], NEST) <= 0.0035, pos             # within the pocket's clearance


def _calibrate(harness, kb, plan):
    port = harness.new_port(plan)
    node = PlanNode(id="cal", operator="calibrate-position",
                    operands={"robot": "robot-1", "part": "part-1", "place": "positioning-device"}, level=1)
    harness.sim.teleport(*plan.positions["positioning-device"]["approach"])
    harness.sim.step(8)
    return port, port.execute(node, kb.operators["calibrate-position"], None)


def test_calibration_by_touch_finds_a_seated_part_and_no_part(harness):
    kb = load_kb()
    plan = load_plan(builtin_plan_path(), kb=kb)
    sim = harness.sim
    sim.reset()
    pb.resetBasePositionAndOrientation(sim.part, (NEST[0] + 0.002, NEST[1], FEEDER_TOP + PART_HALF[2] + 0.001),
                                       (0, 0, 0, 1), physicsClientId=sim.client)
    sim.step(60)
    port, ex = _calibrate(harness, kb, plan)
    cal = ex.data["calibration"]
    assert ex.ok and ex.data["effects"] is True and cal["touched"] and cal["seated"], cal
    assert abs(cal["dz"]) <= 0.004
    # the regrasp goes to the measured pose; the fingers are open again for it
    assert port.pose_of("positioning-device", "work") == pytest.approx(cal["grasp_pose"], abs=1e-4)
    assert sim.discrete("gripper-state") == "open"
    # the part was touched, not pushed away
    pos, lean = _part(sim)
    assert math.dist(pos[:2], NEST) < 0.004 and lean < 0.02

    sim.reset()          # no part in the device: nothing is touched, nothing is calibrated
    port, ex = _calibrate(harness, kb, plan)
    cal = ex.data["calibration"]
    assert ex.data["effects"] is False and not cal["touched"] and not cal["seated"]
    assert port.pose_of("positioning-device", "work") == plan.positions["positioning-device"]["work"]


def test_an_empty_feeder_waits_a_bounded_simulated_time_for_its_supply(harness):
    sim = harness.sim
    sim.reset()
    sim.arm_for_move("feeder-empty")
    assert sim.discrete("feeder-stock", "feeder-1") is False and sim.discrete("part-in-feeder", "feeder-1") is False
    t0 = sim.sim_time
    ans = sim.server.request("FEED", device="feeder-1", wait_s=2.0)
    assert ans["ok"] is False and ans["waited_s"] == pytest.approx(2.0, abs=0.02)
    assert sim.sim_time - t0 == pytest.approx(2.0, abs=0.02)     # simulated, not wall-clock, seconds
    assert sim.discrete("part-in-feeder", "feeder-1") is False

    sim.reset()
    from cell.sim.faults import Provocation
    sim.arm_for_move(Provocation.make("feeder-empty", refill_after=0.5))
    ans = sim.server.request("FEED", device="feeder-1", wait_s=2.0)
    assert ans["ok"] is True and 0.5 <= ans["waited_s"] < 0.6
    assert sim.discrete("part-in-feeder", "feeder-1") is True and sim.discrete("feeder-stock", "feeder-1") is True


def test_simulated_controllers_answer_in_simulated_time(harness):
    sim = harness.sim
    sim.reset()
    # a move takes far longer than 1 ms to simulate on any machine; the simulated
    # controller still answers it (a loaded machine is not a controller that does not answer)
    t = time.monotonic()
    ans = sim.server.request("MOVE_WC", x=0.35, y=0.05, z=0.38, q=0.0, timeout=0.001)
    assert time.monotonic() - t > 0.001 and ans["status"] == "done"
    assert sim.server.last_status == "ok"
    # the link faults still time out
    sim.inject_fault("controller-late", delay_s=0.5)
    with pytest.raises(ControllerTimeout):
        sim.server.request("GET_SPEED", timeout=0.1)
    sim.clear_faults()
    sim.inject_fault("controller-not-answering")
    waited, t = sim.link_wait_s, time.monotonic()
    with pytest.raises(ControllerTimeout):
        sim.server.request("GET_SPEED", timeout=5.0)
    # the client waited its timeout in simulated time, not on the wall clock
    assert sim.link_wait_s - waited == pytest.approx(5.0) and time.monotonic() - t < 1.0
    sim.clear_faults()
