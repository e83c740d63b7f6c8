"""Training episodes on the simulated cell: one operation, maybe a provoked error.

:func:`run_episode` resets the scene (``restoreState``, no reloading), sets up
the operation (``approach-grasp``, ``transfer``, ``approach-ungrasp``), arms
the provocation, runs the operation's guarded move *through the operational
server* (the same path the supervisor uses), and labels the episode from what
happened (:mod:`cell.sim.labels`). The F/T trace is kept whole and as the
paper's 15-sample window around the failure (UCI shape and units).

>>> from cell.sim import SimCell
>>> with SimCell(seed=3) as sim:
...     ep = run_episode(sim, "approach-ungrasp")
>>> ep.label, ep.window.shape, ep.deviation is None
('normal', (15, 6), True)
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .bullet import p
from .faults import APPLIES, Provocation, arm_object, motion_direction
from .geometry import FEEDER_TOP, FEEDERS, FINGER_OPEN, FIXTURE_XY, JIG_FLOOR, PART_BELOW_TIPS, TOOL_LENGTH
from .labels import label_episode
from .scene import SimCell

__all__ = ["Episode", "run_episode", "plan_operation", "grasp_mount_z", "ungrasp_mount_z", "OPERATIONS", "WINDOW"]

log = logging.getLogger(__name__)

OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")
WINDOW = 15
APPROACH_HEIGHT = 0.10


@dataclass
class Episode:
    """One labelled run of an operation.

    ``trace`` (T, 6) and ``window`` (15, 6) in N and N·m (Fx Fy Fz Tx Ty Tz);
    ``labels`` the paper's attributes; ``label`` the flat (UCI) class;
    ``deviation`` what the low-level monitor reported (``None``: none).
    """

    operation: str
    trace: np.ndarray
    window: np.ndarray
    labels: dict[str, str]
    label: str
    deviation: dict | None
    window_start: int = 0
    provocation: dict | None = None
    status: str = "done"
    paper_label: str | None = None
    meta: dict[str, Any] = field(default_factory=dict)


def grasp_mount_z(tool_length: float = TOOL_LENGTH) -> float:
    """Height of the mount point when the fingers of a tool ``tool_length`` long grasp the part in the feeder."""
    return FEEDER_TOP + 0.01 + tool_length


def ungrasp_mount_z(tool_length: float = TOOL_LENGTH) -> float:
    """Height of the mount point when the grasped part sits on the jig's floor."""
    return JIG_FLOOR + 0.003 + PART_BELOW_TIPS + tool_length


def plan_operation(sim: SimCell, operation: str) -> tuple[list[float], list[float], float]:
    """The start pose, target pose and speed of ``operation``'s guarded move, jittered from ``sim.rng``."""
    rng = sim.rng
    j = lambda s: float(rng.normal(0.0, s))  # noqa: E731
    q = j(0.03)
    if operation == "approach-grasp":
        fx, fy = FEEDERS["feeder-1"]
        x, y = fx + j(0.0015), fy + j(0.0015)
        z = grasp_mount_z()
        return [x, y, z + APPROACH_HEIGHT + j(0.005), q], [x, y, z, q], 1.0 + j(0.08)
    if operation == "approach-ungrasp":
        x, y = FIXTURE_XY[0] + j(0.001), FIXTURE_XY[1] + j(0.001)
        z = ungrasp_mount_z()
        return [x, y, z + APPROACH_HEIGHT + j(0.005), q], [x, y, z, q], 1.0 + j(0.08)
    if operation == "transfer":
        fx, fy = FEEDERS["feeder-1"]
        z = 0.36 + j(0.005)
        return ([fx + j(0.002), fy + j(0.002), z, q], [FIXTURE_XY[0] + j(0.002), FIXTURE_XY[1] + j(0.002), z, q],
                2.6 + j(0.15))
    raise ValueError(f"unknown operation '{operation}' (known: {', '.join(OPERATIONS)})")


def _episode_provocation(sim: SimCell, operation: str, provocation: Provocation | str | None) -> Provocation | None:
    """The provocation of the episode: the one given, else the one armed with ``sim.provoke``."""
    if operation not in OPERATIONS:
        raise ValueError(f"unknown operation '{operation}' (known: {', '.join(OPERATIONS)})")
    if isinstance(provocation, str):
        provocation = Provocation.make(provocation)
    if provocation is not None and operation not in APPLIES.get(provocation.kind, (operation,)):
        raise ValueError(f"provocation '{provocation.kind}' does not apply to {operation} "
                         f"(only to {', '.join(APPLIES[provocation.kind])})")
    if provocation is None and sim.provocation is not None:
        provocation = sim.provocation
    sim.provocation = None
    return provocation


def _set_up_part(sim: SimCell, operation: str, kind: str | None) -> dict[str, str] | None:
    """The part in the feeder (approach-grasp) or in the fingers (the others), as the provocation wants."""
    rng = sim.rng
    object_attrs = None
    if operation == "approach-grasp":
        if kind == "missing-part":
            sim.feeder_part["feeder-1"] = False
        elif kind == "misplaced-part":
            # off its nest sideways (tool y), so a finger comes down on it
            off = [float(rng.normal(0.0, 0.003)), float(rng.choice([-1, 1]) * rng.uniform(0.024, 0.034))]
            sim.put_part_in_feeder(off)
            object_attrs = {"obj_size": "small", "obj_hardness": "hard", "obj_weight": "low"}
        else:
            sim.put_part_in_feeder((float(rng.normal(0, 0.001)), float(rng.normal(0, 0.001))))
        sim._set_fingers(sim.tool_on_wrist, FINGER_OPEN)
    else:
        part = sim.defective_part if kind == "defective-part" else sim.part
        sim.grasp(part)
        if kind == "defective-part":
            object_attrs = {"obj_size": "large", "obj_hardness": "hard", "obj_weight": "high"}
    return object_attrs


def _set_up(sim: SimCell, operation: str, prov: Provocation | None, start, target, speed):
    """The scene at the start of ``operation`` with ``prov`` armed; returns (object attributes, increments)."""
    rng = sim.rng
    holding = operation != "approach-grasp"
    kind = prov.kind if prov is not None else None
    if kind == "wrong-tool":
        sim._detach_tool()
        sim._settle_tools()
        sim._attach_tool(("gripper-2", "gripper-3")[int(rng.integers(2))])
    tool_scale = sim.tips_below_mount() / TOOL_LENGTH
    sim.teleport(*start)
    object_attrs = _set_up_part(sim, operation, kind)
    sim.step(16)  # let the quill, fingers and grasp settle after the teleport
    steps = sim.server.plan(start, target, speed)
    sample_dt = sim.dt * sim.steps_per_sample
    if prov is not None and prov.is_object:
        object_attrs = arm_object(sim, prov, steps, holding, sample_dt, tool_scale)
    elif kind == "slippage":
        sim.slip_at = int(rng.integers(2, max(3, len(steps) // 2)))
    if kind == "wrong-tool":
        object_attrs = {"obj_size": "large", "obj_hardness": "hard", "obj_weight": "high"}
    return object_attrs, steps


def _window(sim: SimCell, trace: np.ndarray, truth: dict, result: dict) -> tuple[np.ndarray, int]:
    """The trace padded to the window's length, and where the 15-sample window starts.

    A failure's window starts up to two samples before its onset; a normal
    run's is taken at a random phase (initial, middle, terminal), which the
    labels then record.
    """
    attrs = truth["attributes"]
    T = trace.shape[0]
    if T < WINDOW:
        trace = np.vstack([trace, np.repeat(trace[-1:], WINDOW - T, axis=0)])
        T = WINDOW
    onset = truth["onset"]
    if result.get("deviation") is not None and (onset is None or result["deviation"]["sample"] < onset):
        onset = result["deviation"]["sample"]
    if onset is not None and attrs.get("behavior") == "failure" and "failure_type" in attrs:
        start_i = onset - int(sim.rng.integers(0, 3))
    elif attrs.get("behavior") == "normal":
        phase = ("initial", "middle", "terminal")[int(sim.rng.integers(3))]
        attrs["phase"] = phase
        start_i = {"initial": 0, "middle": (T - WINDOW) // 2, "terminal": T - WINDOW}[phase]
    else:
        start_i = (onset - 1) if onset is not None else T - WINDOW
    return trace, int(min(max(0, start_i), T - WINDOW))


def run_episode(sim: SimCell, operation: str, provocation: Provocation | str | None = None, *,
                post_samples: int = 14) -> Episode:
    """Run one episode of ``operation`` on ``sim`` (see the module doc)."""
    provocation = _episode_provocation(sim, operation, provocation)
    sim.reset()
    prov = provocation.resolved(sim.rng, operation) if provocation is not None else None
    start, target, speed = plan_operation(sim, operation)
    holding = operation != "approach-grasp"
    object_attrs, steps = _set_up(sim, operation, prov, start, target, speed)
    sample_dt = sim.dt * sim.steps_per_sample
    ob = sim.active_obstacle
    ob_start = np.array(p.getBasePositionAndOrientation(ob.body, physicsClientId=sim.client)[0]) if ob else None
    sim.contact_log = []
    sim.sample_index = 0
    result = sim.server.request("MOVE_WC", target=target, speed=speed, post_samples=post_samples)
    behavior = sim.monitor.svc_get_behavior()
    trace = np.asarray(behavior["trace"], dtype=float).reshape(-1, 6)
    other_moved = 0.0
    if ob is not None:
        # how far the object gave way while touching the robot, beyond its own motion
        end = np.array(p.getBasePositionAndOrientation(ob.body, physicsClientId=sim.client)[0])
        planned = ob_start + sim.obstacle_path[1] * (sim.sample_index * sample_dt)
        other_moved = float(np.linalg.norm(end - planned))
    truth = label_episode(sim, operation, prov, motion_direction(steps), holding=holding, other_moved=other_moved,
                          object_attrs=object_attrs)
    trace, start_i = _window(sim, trace, truth, result)
    attrs = truth["attributes"]
    window = trace[start_i:start_i + WINDOW].copy()
    sim.last_truth = dict(attrs, label=truth["label"])
    meta = {"seed": sim.seed, "onset": truth["onset"], "contacts": truth["contacts"][:12],
            "samples": int(trace.shape[0]), "status": result.get("status"), "paper_label": truth["paper_label"]}
    return Episode(operation, trace, window, attrs, truth["label"], result.get("deviation"), start_i,
                   prov.as_dict() if prov is not None else None, result.get("status", "done"),
                   truth["paper_label"], meta)
