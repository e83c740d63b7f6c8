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
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np


from .labels import label_episode
from .provoke import APPLIES, Provocation
from .scene import p  # noqa: E402  (pybullet, imported quietly)
from .scene import (FEEDER_TOP, FEEDERS, FINGER_OPEN, FIXTURE_XY, JIG_FLOOR,
                    PART_BELOW_TIPS, PART_HALF, TOOL_LENGTH, SimCell)

__all__ = ["Episode", "run_episode", "OPERATIONS", "WINDOW"]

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


def _grasp_mount_z(tool_length: float = TOOL_LENGTH) -> float:
    return FEEDER_TOP + 0.01 + tool_length


def _ungrasp_mount_z(tool_length: float = TOOL_LENGTH) -> float:
    return JIG_FLOOR + 0.003 + PART_BELOW_TIPS + tool_length


def _plan(sim: SimCell, operation: str) -> tuple[list[float], list[float], float]:
    rng = sim.rng
    j = lambda s: float(rng.normal(0.0, s))  # noqa: E731
    q = j(0.03)
    if operation == "approach-grasp":
        fx, fy = FEEDERS["feeder-1"]
        x, y = fx + j(0.0015), fy + j(0.0015)
        z = _grasp_mount_z()
        return [x, y, z + APPROACH_HEIGHT + j(0.005), q], [x, y, z, q], 1.0 + j(0.08)
    if operation == "approach-ungrasp":
        x, y = FIXTURE_XY[0] + j(0.001), FIXTURE_XY[1] + j(0.001)
        z = _ungrasp_mount_z()
        return [x, y, z + APPROACH_HEIGHT + j(0.005), q], [x, y, z, q], 1.0 + j(0.08)
    if operation == "transfer":
        fx, fy = FEEDERS["feeder-1"]
        z = 0.36 + j(0.005)
        return ([fx + j(0.002), fy + j(0.002), z, q], [FIXTURE_XY[0] + j(0.002), FIXTURE_XY[1] + j(0.002), z, q],
                2.6 + j(0.15))
    raise ValueError(f"unknown operation '{operation}' (known: {', '.join(OPERATIONS)})")


def _part_pose_in_feeder(sim: SimCell, offset=(0.0, 0.0)) -> None:
    fx, fy = FEEDERS["feeder-1"]
    p.resetBasePositionAndOrientation(sim.part, (fx + offset[0], fy + offset[1], FEEDER_TOP + PART_HALF[2] + 0.0005),
                                      (0, 0, 0, 1), physicsClientId=sim.client)


def _body_point(sim: SimCell, pose, body: str, side: str, tool_scale: float) -> tuple[np.ndarray, float]:
    """World point of the face of ``body`` on ``side`` when the mount is at ``pose``, and its half size."""
    x, y, z, q = pose
    tips = z - TOOL_LENGTH * tool_scale
    if body == "part":
        centre, half = np.array([0.0, 0.0, tips - z - PART_BELOW_TIPS + PART_HALF[2]]), np.array([0.02, 0.02, 0.03])
    elif body == "fingers":
        centre, half = np.array([0.0, 0.0, tips - z + 0.03 * tool_scale]), np.array([0.015, 0.05, 0.035]) * tool_scale
    elif body == "tool_tubes":
        centre, half = np.array([-0.045, 0.0, -0.02]) * tool_scale, np.array([0.015, 0.015, 0.01]) * tool_scale
        side = "back" if side in ("front", "bottom") else side
    else:
        centre, half = np.array([0.0, 0.0, -0.03]) * tool_scale, np.array([0.03, 0.05, 0.03]) * tool_scale
    axis = {"front": (0, 1), "back": (0, -1), "left": (1, 1), "right": (1, -1), "bottom": (2, -1)}[side]
    local = centre.copy()
    local[axis[0]] += axis[1] * half[axis[0]]
    c, s = math.cos(q), math.sin(q)
    world = np.array([x + c * local[0] - s * local[1], y + s * local[0] + c * local[1], z + local[2]])
    return world, float(half[axis[0]])


def _side_normal(side: str, q: float) -> np.ndarray:
    v = {"front": (1, 0, 0), "back": (-1, 0, 0), "left": (0, 1, 0), "right": (0, -1, 0), "bottom": (0, 0, -1)}[side]
    c, s = math.cos(q), math.sin(q)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]], dtype=float)


def _arm_object(sim: SimCell, prov: Provocation, steps: list[list[float]], holding: bool, sample_dt: float,
                tool_scale: float) -> dict[str, str]:
    rng = sim.rng
    sizes = [ob for ob in sim.obstacles if ob.size == prov.size]
    ob = sizes[int(rng.integers(len(sizes)))]
    n = len(steps)
    i_hit = min(n - 1, max(1, int(round(prov.at * n))))
    body = prov.body if (holding or prov.body != "part") else "fingers"
    side = prov.side
    q = steps[i_hit][3]
    if prov.motion == "still":
        # a still object is met by the face leading the motion
        direction = _motion_dir(steps)
        if holding and sim_motion_vertical(steps):
            body = "part"           # the part leads a downward move: nothing else can meet a still object
        elif holding and body not in ("part", "tool", "fingers"):
            body = ("part", "tool", "fingers")[int(rng.integers(3))]
        elif not holding and body not in ("fingers", "tool"):
            # under a finger, or in the gap between them, under the palm's bottom
            body = "fingers" if rng.random() < 0.6 else "tool"
        face, side = _leading_face(sim, steps[i_hit], body, direction, tool_scale)
        normal = direction          # the outward normal of the leading face
        velocity = np.zeros(3)
        lateral = rng.uniform(-0.7, 0.7, 3) * ob.half
    else:
        face, _ = _body_point(sim, steps[i_hit], body, side, tool_scale)
        normal = _side_normal(side, q)
        t_hit = (i_hit + 1) * sample_dt
        face = face + normal * (prov.speed * t_hit)
        velocity = -normal * prov.speed
        lateral = rng.uniform(-0.5, 0.5, 3) * ob.half
    if body == "fingers" and side in ("bottom", "front", "back"):
        # under or before one finger (or both, for a large object), not the gap between them
        opening = (0.025 if holding else FINGER_OPEN) * tool_scale
        which = int(rng.integers(3)) if ob.size == "large" else int(rng.integers(2))
        offset = (opening, -opening, 0.0)[which]
        c, s_ = math.cos(q), math.sin(q)
        face = face + np.array([-s_ * offset, c * offset, 0.0])
        lateral = lateral * 0.3
    lateral[int(np.argmax(np.abs(normal)))] = 0.0
    centre = face + normal * (ob.half + 0.002) + lateral
    soft = prov.hardness == "soft"
    stiffness = float(rng.uniform(4e3, 2e4)) if soft else float(rng.uniform(3e5, 1e6))
    damping = float(rng.uniform(30, 120)) if soft else float(rng.uniform(2e3, 6e3))
    # weight: the object's mass and how hard the hand holds (still) or pushes (moving) it
    if prov.weight == "low":
        mass = float(rng.uniform(0.05, 0.3))
        hold = float(rng.uniform(2.0, 12.0)) if prov.motion == "still" else float(rng.uniform(20.0, 80.0))
    else:
        mass = float(rng.uniform(1.0, 4.0))
        hold = float(math.exp(rng.uniform(math.log(150), math.log(2500))))
    sim.place_obstacle(ob, tuple(centre), hold_force=hold, stiffness=stiffness, damping=damping, mass=mass,
                       velocity=tuple(velocity))
    return {"obj_size": prov.size, "obj_hardness": prov.hardness, "obj_weight": prov.weight}


def sim_motion_vertical(steps) -> bool:
    d = _motion_dir(steps)
    return abs(d[2]) > 0.7


def _motion_dir(steps) -> np.ndarray:
    d = np.subtract(steps[-1][:3], steps[0][:3])
    n = np.linalg.norm(d)
    return d / n if n > 0 else np.zeros(3)


def _leading_face(sim, pose, body, direction, tool_scale):
    """The world point and side name of ``body``'s face that leads a motion along ``direction``."""
    q = pose[3]
    c, s = math.cos(-q), math.sin(-q)
    local = np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1], direction[2]])
    axis = int(np.argmax(np.abs(local)))
    side = {(0, 1): "front", (0, -1): "back", (1, 1): "left", (1, -1): "right", (2, -1): "bottom", (2, 1): "back"}[
        (axis, 1 if local[axis] > 0 else -1)]
    face, _ = _body_point(sim, pose, body, side, tool_scale)
    return face, side


def run_episode(sim: SimCell, operation: str, provocation: Provocation | str | None = None, *,
                post_samples: int = 14) -> Episode:
    """Run one episode of ``operation`` on ``sim`` (see the module doc)."""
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
    sim.reset()
    rng = sim.rng
    prov = provocation.resolved(rng, operation) if provocation is not None else None
    start, target, speed = _plan(sim, operation)
    holding = operation != "approach-grasp"
    kind = prov.kind if prov is not None else None
    if kind == "wrong-tool":
        sim._detach_tool()
        sim._settle_tools()
        sim._attach_tool(("gripper-2", "gripper-3")[int(rng.integers(2))])
    tool_scale = sim.tips_below_mount() / TOOL_LENGTH
    sim.teleport(*start)
    object_attrs = None
    if operation == "approach-grasp":
        if kind == "missing-part":
            sim.feeder_part["feeder-1"] = False
        elif kind == "misplaced-part":
            # off its nest sideways (tool y), so a finger comes down on it
            off = [float(rng.normal(0.0, 0.003)), float(rng.choice([-1, 1]) * rng.uniform(0.024, 0.034))]
            _part_pose_in_feeder(sim, off)
            object_attrs = {"obj_size": "small", "obj_hardness": "hard", "obj_weight": "low"}
        else:
            _part_pose_in_feeder(sim, (float(rng.normal(0, 0.001)), float(rng.normal(0, 0.001))))
        sim._set_fingers(sim.tool_on_wrist, FINGER_OPEN)
    else:
        part = sim.defective_part if kind == "defective-part" else sim.part
        sim.grasp(part)
        if kind == "defective-part":
            object_attrs = {"obj_size": "large", "obj_hardness": "hard", "obj_weight": "high"}
    sim.step(16)  # let the quill, fingers and grasp settle after the teleport
    steps = sim.server.plan(start, target, speed)
    sample_dt = sim.dt * sim.steps_per_sample
    if prov is not None and prov.is_object:
        object_attrs = _arm_object(sim, prov, steps, holding, sample_dt, tool_scale)
    elif kind == "slippage":
        sim.slip_at = int(rng.integers(2, max(3, len(steps) // 2)))
    if kind == "wrong-tool":
        object_attrs = {"obj_size": "large", "obj_hardness": "hard", "obj_weight": "high"}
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
    truth = label_episode(sim, operation, prov, _motion_dir(steps), holding=holding, other_moved=other_moved,
                          object_attrs=object_attrs)
    attrs = truth["attributes"]
    T = trace.shape[0]
    if T < WINDOW:
        trace = np.vstack([trace, np.repeat(trace[-1:], WINDOW - T, axis=0)])
        T = WINDOW
    onset = truth["onset"]
    if result.get("deviation") is not None and (onset is None or result["deviation"]["sample"] < onset):
        onset = result["deviation"]["sample"]
    if onset is not None and attrs.get("behavior") == "failure" and "failure_type" in attrs:
        start_i = onset - int(rng.integers(0, 3))
    elif attrs.get("behavior") == "normal":
        phase = ("initial", "middle", "terminal")[int(rng.integers(3))]
        attrs["phase"] = phase
        start_i = {"initial": 0, "middle": (T - WINDOW) // 2, "terminal": T - WINDOW}[phase]
    else:
        start_i = (onset - 1) if onset is not None else T - WINDOW
    start_i = int(min(max(0, start_i), T - WINDOW))
    window = trace[start_i:start_i + WINDOW].copy()
    sim.last_truth = dict(attrs, label=truth["label"])
    meta = {"seed": sim.seed, "onset": truth["onset"], "contacts": truth["contacts"][:12],
            "samples": int(T), "status": result.get("status"), "paper_label": truth["paper_label"]}
    return Episode(operation, trace, window, attrs, truth["label"], result.get("deviation"), start_i,
                   prov.as_dict() if prov is not None else None, result.get("status", "done"),
                   truth["paper_label"], meta)
