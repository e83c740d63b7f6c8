"""Dynamic persistence (Fig. 11), methods, the low-level monitor's services and device faults."""
from __future__ import annotations

import time

import numpy as np
import pytest

from cell.errors import ConnectionLost, ControllerFault, ControllerTimeout, SensorFault, SlotError
from cell.model import load_cell_model
from cell.sim import SimCell
from cell.sim.episodes import run_episode


@pytest.fixture(scope="module")
def cell():
    sim = SimCell(seed=2)
    frames = load_cell_model(request_timeout=0.5)
    sim.bind(frames)
    yield sim, frames
    sim.close()


@pytest.fixture
def fresh(cell):
    sim, frames = cell
    sim.clear_faults()
    sim.reset()
    sim.teleport(0.30, 0.0, 0.40, 0.0)
    sim.step(16)
    return sim, frames


def test_reading_a_device_slot_asks_the_controller_every_time(fresh):
    sim, frames = fresh
    before = sim.server.requests.get("GET_POSITION", 0)
    p1 = frames.get("scara_1", "current_position")
    p2 = frames.get("blearn_robot", "current_position")   # through supported_by: the same device
    assert sim.server.requests["GET_POSITION"] == before + 2
    assert p1 == pytest.approx([0.30, 0.0, 0.40, 0.0], abs=2e-3) and p2 == pytest.approx(p1, abs=1e-4)
    # the robot moves behind the model's back (another client): the next read sees it, no stale copy
    sim.server.request("MOVE_WC", x=0.45, y=0.1, z=0.35, guarded=False)
    assert frames.get("scara_1", "current_position")[:3] == pytest.approx([0.45, 0.1, 0.35], abs=2e-3)


def test_writing_current_position_moves_the_robot(fresh):
    sim, frames = fresh
    answer = frames.set("blearn_robot", "current_position", [0.40, -0.10, 0.30, 0.2])
    assert answer["status"] == "done"
    x, y, z, q = sim.position()
    assert [x, y, z] == pytest.approx([0.40, -0.10, 0.30], abs=2e-3) and q == pytest.approx(0.2, abs=0.02)
    assert "current_position" not in frames.frame("scara_1").slots   # nothing cached in the frame


def test_if_read_and_if_write_demons_of_the_controller(fresh):
    sim, frames = fresh
    frames.set("scara_1", "speed", 0.5)          # inherited from the controller via controlled_by
    assert sim.speed == 0.5 and frames.get("scara_1", "speed") == 0.5
    sim.speed = 1.5                               # changed at the controller: the slot follows
    assert frames.get("scara_ctrl_1", "speed") == 1.5
    frames.set("scara_ctrl_1", "output", 0x1A5)
    assert frames.get("scara_ctrl_1", "output") == 0xA5    # a byte
    assert frames.get("gripper_1", "gripper_state") == "open"
    assert frames.get("tool_place_2", "tool_present") is True and frames.get("tool_place_1", "tool_present") is False
    assert frames.get("fixture_1", "jig_present") is True
    sim.jig_present = False
    assert frames.get("fixture_1", "jig_present") is False
    assert frames.get("tool_magazine_1", "tool_on_wrist") == "gripper-1"
    with pytest.raises(SlotError, match="no if_write"):
        frames.set("fixture_1", "jig_present", True)


def test_methods_are_bound_to_the_controller_server(fresh):
    sim, frames = fresh
    r = frames.call("scara_1", "move_wc", 0.35, 0.2, 0.33, 0.0)
    assert r["status"] == "done" and sim.position()[:3] == pytest.approx([0.35, 0.2, 0.33], abs=2e-3)
    r = frames.call("scara_ctrl_1", "hardhome")
    assert sim.position()[:3] == pytest.approx([0.30, 0.0, 0.40], abs=2e-3)
    with pytest.raises(TypeError, match="takes 4 positional arguments"):
        frames.call("scara_1", "move_wc", 1, 2, 3, 4, 5)
    assert frames.call("feeder_2", "feed")["value"] is True and sim.feeder_stock["feeder-2"] == 19
    errors = frames.get("scara_1", "robot_errors")
    assert errors == []
    r = frames.call("scara_1", "move_wc", 2.0, 0.0, 0.3, 0.0)     # out of reach: a robot error report
    assert r["status"] == "error" and "reach" in frames.get("scara_1", "robot_errors")[0]["message"]


def test_controller_not_answering_raises_typed_timeout_quickly(fresh):
    sim, frames = fresh
    sim.inject_fault("controller-not-answering")
    t = time.monotonic()
    with pytest.raises(ControllerTimeout) as info:
        frames.get("scara_1", "current_position")
    assert time.monotonic() - t < 1.0                   # the frames' 0.5 s timeout, not a hang
    assert info.value.fault == "controller-not-answering" and isinstance(info.value, ControllerFault)
    sim.clear_faults()
    sim.inject_fault("controller-late", delay_s=0.05)
    assert frames.get("scara_1", "current_position") is not None       # late but within the timeout
    assert sim.monitor.request("CONSULT_SENSOR", sensor="controller")["value"] == "late"
    sim.inject_fault("controller-late", delay_s=2.0)
    with pytest.raises(ControllerTimeout):
        frames.get("scara_1", "speed")
    sim.clear_faults()
    sim.inject_fault("connection-lost")
    with pytest.raises(ConnectionLost) as info:
        frames.call("scara_1", "hardhome")
    assert info.value.fault == "connection-lost"


def test_ft_signal_faults_are_detected_and_stop_the_move(fresh):
    sim, frames = fresh
    for kind, health in (("ft-dropout", "dropout"), ("ft-frozen", "frozen"), ("ft-saturated", "saturated"),
                         ("ft-nan", "nan")):
        sim.clear_faults()
        sim.inject_fault(kind, from_sample=3)
        ep = run_episode(sim, "approach-ungrasp")
        assert ep.status == "interrupted" and ep.deviation["kind"] == "signal"
        assert ep.deviation["name"] == f"ft-{health}"
        assert frames.get("ft_sensor_1", "signal") == health
        with pytest.raises(SensorFault) as info:
            frames.get("ft_sensor_1", "reading")
        assert info.value.fault == f"ft-{health}"
    sim.clear_faults()


def test_stuck_sensor_and_gripper_that_does_not_close(fresh):
    sim, frames = fresh
    sim.inject_fault("sensor-stuck", sensor="part-in-feeder", value=True, device="feeder-1")
    sim.feeder_part["feeder-1"] = False
    assert frames.get("feeder_1", "part_present") is True          # stuck at true
    assert frames.get("feeder_2", "part_present") is True
    sim.clear_faults()
    run_episode(sim, "approach-grasp")
    sim.inject_fault("gripper-not-closing")
    assert frames.call("gripper_1", "grip", "close")["value"] == "open"
    sim.clear_faults()
    assert frames.call("gripper_1", "grip", "close")["value"] == "clamping"


def test_profile_monitoring_interrupts_on_a_band_breach(fresh):
    sim, frames = fresh
    mon = sim.monitor
    # a band around nominal approach-ungrasp traces (what learning.band.NominalBand gives)
    traces = [run_episode(sim, "approach-ungrasp").trace for _ in range(4)]
    T = min(t.shape[0] for t in traces)
    stack = np.stack([t[:T] for t in traces])
    low, high = stack.min(axis=0) - 15.0, stack.max(axis=0) + 15.0
    mon.request("DEFINE_PROFILE", name="au-band", low=low.tolist(), high=high.tolist())
    mon.request("STOP_EVALUATION", name="collision-guard")
    mon.request("MONITOR_PROFILE", name="au-band")
    sim.monitor.reset = _keep(sim.monitor.reset, mon)     # run_episode resets the monitor: keep this set-up
    try:
        ep = run_episode(sim, "approach-ungrasp")
        assert ep.deviation is None and ep.status == "done"
        ep = run_episode(sim, "approach-ungrasp", "object-still")
        assert ep.status == "interrupted" and ep.deviation["kind"] == "profile"
        d = ep.deviation
        assert d["name"] == "au-band" and d["channel"] in ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz") and d["amount"] > 0
        behavior = mon.request("GET_BEHAVIOR")
        assert behavior["deviation"] == d and np.asarray(behavior["trace"]).shape[1] == 6
    finally:
        del sim.monitor.reset
        mon.profile = None
    with pytest.raises(ValueError, match=r"shape \(T, 6\)"):
        mon.request("DEFINE_PROFILE", name="bad", low=[[0, 0]], high=[[1, 1]])


def _keep(reset, mon):
    def wrapped():
        profile, evaluating = mon.profile, set(mon.evaluating)
        reset()
        mon.profile, mon.evaluating = profile, evaluating
    return wrapped


def test_guarded_move_until_a_condition_holds(fresh):
    sim, frames = fresh
    mon = sim.monitor
    # approach the jig holding a part, until the part touches (Fz drops 8 N below the tare)
    from cell.sim.episodes import ungrasp_mount_z

    sim.teleport(0.55, 0.0, ungrasp_mount_z() + 0.05, 0.0)
    sim.grasp(sim.part)
    sim.step(16)
    mon.request("DEFINE_CONDITION", name="touch", channel="Fz", op="<", threshold=-8.0)
    r = frames.call("scara_1", "move_guarded", 0.55, 0.0, ungrasp_mount_z() - 0.02, 0.0, until="touch")
    assert r["status"] == "condition"
    assert sim.position()[2] == pytest.approx(ungrasp_mount_z(), abs=0.006)
    with pytest.raises(ValueError, match="unknown channel"):
        mon.request("DEFINE_CONDITION", name="x", channel="Fw", op=">", threshold=1)
