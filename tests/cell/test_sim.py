"""The simulated cell: nominal runs, provoked errors, ground truth, determinism, monitor services."""
from __future__ import annotations

import numpy as np
import pytest

from cell.sim import SimCell
from cell.sim.faults import APPLIES, PROVOKE_KINDS, Provocation
from cell.sim.episodes import WINDOW, ungrasp_mount_z, run_episode


@pytest.fixture(scope="module")
def sim():
    s = SimCell(seed=11)
    yield s
    s.close()


def test_nominal_approach_ungrasp_has_no_deviation(sim):
    for _ in range(3):
        ep = run_episode(sim, "approach-ungrasp")
        assert ep.deviation is None and ep.status == "done"
        assert ep.label == "normal" and ep.labels["part_status"] == "ok" and ep.labels["phase"] in ("initial", "middle", "terminal")
        assert ep.window.shape == (WINDOW, 6) and ep.trace.shape[1] == 6 and ep.trace.shape[0] >= WINDOW
        # UCI-like magnitudes: tool + part weight ~ +20 N on Fz, small lateral forces
        assert 10 < ep.window[:, 2].mean() < 30 and np.abs(ep.window[:, :2]).max() < 10
        assert abs(sim.position()[2] - ungrasp_mount_z()) < 0.003   # the part was brought to the jig


def test_object_in_path_interrupts_and_is_labelled_part_bottom(sim):
    prov = Provocation.make("object-still", body="part", weight="high", hardness="hard", size="large", at=0.5)
    ep = run_episode(sim, "approach-ungrasp", prov)
    assert ep.deviation is not None and ep.status == "interrupted"
    # the guarded move stopped well above its target
    assert sim.position()[2] > ungrasp_mount_z() + 0.02
    assert ep.labels["behavior"] == "failure" and ep.label == "obstruction"
    assert ep.labels["affected_body"] == "part" and ep.labels["part_region"] == "bottom"
    assert ep.labels["obj_size"] == "large" and ep.labels["obj_hardness"] == "hard" and ep.labels["obj_weight"] == "high"
    # the obstruction presses the part up: a large negative Fz in the window, as in UCI LP4
    assert ep.window[:, 2].min() < -150
    # the window holds the failure: its first samples come before the onset
    assert ep.window_start <= ep.meta["onset"] < ep.window_start + 4


def test_moving_object_from_the_left_hits_the_tool_on_its_left(sim):
    prov = Provocation.make("object-moving", body="tool", side="left", weight="high", hardness="hard",
                            size="large", at=0.5, speed=0.4)
    ep = run_episode(sim, "approach-ungrasp", prov)
    assert ep.status == "interrupted"
    assert ep.labels["affected_body"] == "tool" and ep.labels["tool_region"] == "left"
    assert ep.label in ("collision", "obstruction")


def test_same_seed_gives_identical_traces_and_labels():
    def run(seed):
        out = []
        with SimCell(seed=seed) as s:
            for op, k in (("approach-ungrasp", "object"), ("transfer", None), ("approach-grasp", "object-moving")):
                ep = run_episode(s, op, k)
                out.append((ep.trace, ep.window, ep.labels, ep.label))
        return out

    a, b, c = run(5), run(5), run(6)
    for x, y in zip(a, b):
        assert np.array_equal(x[0], y[0]) and np.array_equal(x[1], y[1]) and x[2:] == y[2:]
    assert not all(np.array_equal(x[0], z[0]) for x, z in zip(a, c))


@pytest.mark.parametrize("kind", PROVOKE_KINDS)
def test_each_provoked_kind_appears(sim, kind):
    op = APPLIES.get(kind, ("approach-ungrasp",))[-1]
    # a small light object may miss or only graze (then the label is rightly normal): ask for one that cannot
    prov = Provocation.make(kind, size="large", weight="high", at=0.5) if kind.startswith("object") else kind
    ep = run_episode(sim, op, prov)
    assert ep.provocation["kind"] == kind
    lab = ep.labels
    assert lab["behavior"] == "failure"
    if kind in ("object", "object-still", "object-moving"):
        assert lab.get("failure_type") in ("collision", "obstruction", "fr_collision")
        assert lab["obj_size"] in ("small", "large")
    elif kind == "missing-part":
        assert lab["exception"] == "missing-part" and sim.discrete("part-in-feeder", "feeder-1") is False
    elif kind == "wrong-tool":
        assert lab["exception"] == "wrong-tool"
        assert sim.server.request("READ_INPUT", sensor="tool-attached")["value"] in ("gripper-2", "gripper-3")
        # the longer fingers of the wrong gripper run into the jig
        assert lab.get("failure_type") == "obstruction"
    elif kind == "slippage":
        assert lab["part_status"] == "lost" and lab["exception"] == "slippage"
        # the part's weight is gone from the sensor by the end of the move
        assert ep.trace[-3:, 2].mean() < ep.trace[:3, 2].mean() - 3
    elif kind == "misplaced-part":
        assert lab["exception"] == "misplaced-part" and lab.get("affected_body") == "fingers"
    elif kind == "defective-part":
        assert lab["exception"] == "defective-part" and lab.get("failure_type") == "obstruction"
        assert lab["affected_body"] == "part"


def test_provocation_errors_name_the_culprit(sim):
    with pytest.raises(ValueError, match="unknown provocation 'meteor'"):
        Provocation.make("meteor")
    with pytest.raises(ValueError, match="hardness must be one of soft, hard"):
        Provocation.make("object", hardness="squishy")
    with pytest.raises(ValueError, match="does not apply to transfer"):
        run_episode(sim, "transfer", "missing-part")


def test_discrete_sensors(sim):
    sim.reset()
    read = lambda s, d=None: sim.server.request("READ_INPUT", sensor=s, device=d)["value"]  # noqa: E731
    assert read("tool-attached") == "gripper-1"
    assert read("tool-in-place", "tool_place_1") is False and read("tool-in-place", "tool-place-2") is True
    assert read("gripper-state") == "open" and read("jig-present") is True
    assert read("part-in-feeder", "feeder-2") is True and read("feeder-problem", "feeder_1") is False
    ep = run_episode(sim, "approach-grasp")
    assert ep.label == "normal"
    assert sim.server.request("GRIPPER", command="close")["value"] == "clamping"
    assert sim.server.request("GRIPPER", command="open")["value"] == "open"


def test_tool_exchange(sim):
    sim.reset()
    answer = sim.server.request("TOOL_EXCHANGE", tool="gripper-3")
    assert answer["value"] == "gripper-3" and answer["ok"]
    read = lambda s, d=None: sim.server.request("READ_INPUT", sensor=s, device=d)["value"]  # noqa: E731
    assert read("tool-attached") == "gripper-3"
    assert read("tool-in-place", "tool-place-1") is True and read("tool-in-place", "tool-place-3") is False
    sim.reset()
    assert read("tool-attached") == "gripper-1"


def test_named_positions_of_the_model_are_the_simulated_cell_s(sim):
    from cell.model import load_cell_model
    from cell.sim.episodes import APPROACH_HEIGHT, grasp_mount_z

    fs = load_cell_model()
    assert fs.get("ungrasp_fixture_1", "value")[2] == pytest.approx(ungrasp_mount_z(), abs=1e-3)
    assert fs.get("grasp_feeder_1", "value")[2] == pytest.approx(grasp_mount_z(), abs=1e-3)
    assert fs.get("above_fixture_1", "value")[2] == pytest.approx(ungrasp_mount_z() + APPROACH_HEIGHT, abs=1e-3)


def test_provoke_arms_the_next_episode_and_ground_truth_reports_it(sim):
    sim.provoke("missing-part")
    ep = run_episode(sim, "approach-grasp")
    assert ep.provocation == {"kind": "missing-part"}
    truth = sim.ground_truth()
    assert truth["exception"] == "missing-part" and truth["label"] == "missing_part"
    ep = run_episode(sim, "approach-grasp")          # armed for one episode only
    assert ep.provocation is None and sim.ground_truth()["label"] == "normal"


def test_provocations_armed_for_a_supervised_move(sim):
    """The public provocation API the supervisor's harness uses (no private helpers)."""
    sim.reset()
    sim.present_part()
    read = lambda s, d=None: sim.server.request("READ_INPUT", sensor=s, device=d)["value"]  # noqa: E731
    assert read("part-in-feeder", "feeder-1") is True
    out = sim.arm_for_move("wrong-tool")
    assert out["tool"] != "gripper-1" and read("tool-attached") == out["tool"]
    sim.put_on_wrist("gripper-1")
    assert read("tool-attached") == "gripper-1" and read("gripper-state") == "open"
    # an object on the path of the next move, met where the planned increments reach it
    start = sim.position()
    target = [start[0] + 0.1, start[1], start[2], start[3]]
    out = sim.arm_for_move("object-still", target, operation="move")
    assert out["object"] and sim.active_obstacle is not None
    sim.clear_provocations()
    assert sim.active_obstacle is None and sim.slip_at is None
    sim.arm_for_move("missing-part")
    assert read("part-in-feeder", "feeder-1") is False
    with pytest.raises(ValueError):
        sim.arm_for_move("defective-part")
    with pytest.raises(ValueError):
        sim.arm_for_move("object-moving")        # an object needs the move's target
