"""What the trainer does to the cell: provoked errors (paper §V-B-1) and device faults.

Both are errors put into the simulated cell on purpose, to train and to test
the supervisor; what really happened is labelled afterwards from the
simulation (:mod:`cell.sim.labels`), so a provocation is an intention, not a
label.

*Provoked errors* (external exceptions). "In most cases an object was placed,
either in motion or stopped, in the robot arm motion path." A
:class:`Provocation` says what to do to the next operation; kinds
(``PROVOKE_KINDS``):

``object``           an object in the arm's path; parameters ``motion``
                     (still, moving), ``size`` (small, large), ``hardness``
                     (soft, hard: contact stiffness), ``weight`` (low, high: mass
                     and how firmly it is held), ``body`` aimed at (part, tool,
                     tool_tubes, fingers), ``side`` it comes from (front, left,
                     right, back, bottom), ``speed`` (m/s, moving objects),
                     ``at`` (fraction of the move where it meets the robot)
``object-still``, ``object-moving``  the same with ``motion`` fixed
``misplaced-part``   the part lies off its nest in the feeder (approach-grasp)
``defective-part``   an oversized part that does not fit the jig (approach-ungrasp)
``slippage``         the part slips out of the fingers (transfer, approach-ungrasp)
``missing-part``     no part in the feeder (approach-grasp)
``feeder-empty``     the feeder's stock has run out: no part in it and none to feed
                     (approach-grasp); ``refill_after`` (simulated s) brings its supply
                     back after that long, otherwise only the operator refills it
``wrong-tool``       a gripper other than the planned one is on the wrist

Parameters not given are drawn at random from the cell's generator, so the
same seed gives the same episode. :func:`arm_object` puts the foreign object
where the planned increments of a move will meet it.

*Device faults* (system faults, ``FAULT_KINDS``) are switched on with
:meth:`Faults.inject_fault` until :meth:`Faults.clear_faults`.

:class:`Faults` is a part of :class:`~cell.sim.scene.SimCell`: the trainer's
hand in the cell.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from .bullet import p
from .geometry import FINGER_OPEN, PARK, PART_BELOW_TIPS, PART_HALF, TOOL_LENGTH, fk

__all__ = ["Provocation", "PROVOKE_KINDS", "OBJECT_KINDS", "APPLIES", "draw_provocation", "arm_object",
           "motion_direction", "FAULT_KINDS", "FaultState", "Obstacle", "Faults"]

PROVOKE_KINDS = ("object", "object-still", "object-moving", "misplaced-part", "defective-part",
                 "slippage", "missing-part", "feeder-empty", "wrong-tool")
OBJECT_KINDS = ("object", "object-still", "object-moving")
_CHOICES = {
    "motion": ("still", "moving"),
    "size": ("small", "large"),
    "hardness": ("soft", "hard"),
    "weight": ("low", "high"),
    "body": ("part", "tool", "tool_tubes", "fingers"),
    "side": ("front", "left", "right", "back", "bottom"),
}
# which operations each kind applies to
APPLIES = {
    "misplaced-part": ("approach-grasp",),
    "missing-part": ("approach-grasp",),
    "feeder-empty": ("approach-grasp",),
    "defective-part": ("approach-ungrasp",),
    "slippage": ("transfer", "approach-ungrasp"),
}

FAULT_KINDS = (
    "controller-not-answering", "controller-late", "connection-lost",
    "ft-dropout", "ft-frozen", "ft-saturated", "ft-nan",
    "sensor-stuck", "gripper-not-closing",
)


@dataclass
class Provocation:
    """One provoked error (see the module doc for kinds and parameters)."""

    kind: str
    motion: str | None = None
    size: str | None = None
    hardness: str | None = None
    weight: str | None = None
    body: str | None = None
    side: str | None = None
    speed: float | None = None
    at: float | None = None
    params: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def make(cls, kind: str, **params: Any) -> "Provocation":
        """Validate ``kind`` and ``params``; raises ``ValueError`` naming the culprit."""
        if kind not in PROVOKE_KINDS:
            raise ValueError(f"unknown provocation '{kind}' (known: {', '.join(PROVOKE_KINDS)})")
        known = {f.name for f in fields(cls)} - {"kind", "params"}
        extra = {k: v for k, v in params.items() if k not in known}
        own = {k: v for k, v in params.items() if k in known}
        for key, value in own.items():
            if key in _CHOICES and value is not None and value not in _CHOICES[key]:
                raise ValueError(f"provocation {kind}: {key} must be one of {', '.join(_CHOICES[key])}, not '{value}'")
        if kind == "object-still":
            own["motion"] = "still"
        elif kind == "object-moving":
            own["motion"] = "moving"
        return cls(kind=kind, params=extra, **own)

    @property
    def is_object(self) -> bool:
        return self.kind in OBJECT_KINDS

    def resolved(self, rng: np.random.Generator, operation: str) -> "Provocation":
        """A copy with every parameter an object needs drawn at random where not given."""
        if not self.is_object:
            return self
        pick = lambda key, options: getattr(self, key) or options[int(rng.integers(len(options)))]  # noqa: E731
        motion = pick("motion", _CHOICES["motion"])
        holding = operation != "approach-grasp"
        bodies = ("part", "part", "tool", "fingers", "tool_tubes") if holding else ("tool", "fingers", "fingers", "tool_tubes")
        body = self.body if self.body else (None if motion == "still" else pick("body", bodies))
        if motion == "still":
            side = self.side or "bottom" if operation != "transfer" else (self.side or "front")
        else:
            side = pick("side", ("front", "left", "right", "back"))
        speed = self.speed if self.speed is not None else float(rng.uniform(0.15, 0.6))
        at = self.at if self.at is not None else float(rng.uniform(0.3, 0.75))
        return Provocation(self.kind, motion, pick("size", _CHOICES["size"]), pick("hardness", _CHOICES["hardness"]),
                           pick("weight", _CHOICES["weight"]), body, side, speed, at, dict(self.params))

    def as_dict(self) -> dict[str, Any]:
        d = {f.name: getattr(self, f.name) for f in fields(self) if getattr(self, f.name) not in (None, {})}
        return d


def draw_provocation(rng: np.random.Generator, operation: str, kinds=None, nominal_share: float = 0.25):
    """A random provocation for ``operation`` (``None`` = a nominal run, with
    probability ``nominal_share``), drawn from ``kinds`` (default: objects)."""
    if rng.random() < nominal_share:
        return None
    kinds = [k for k in (kinds or ("object",)) if operation in APPLIES.get(k, (operation,))]
    if not kinds:
        return None
    return Provocation.make(kinds[int(rng.integers(len(kinds)))])


@dataclass
class Obstacle:
    body: int
    half: float
    size: str
    cid: int
    name: str


@dataclass
class FaultState:
    kinds: dict[str, dict[str, Any]] = field(default_factory=dict)

    def active(self, kind: str) -> dict[str, Any] | None:
        return self.kinds.get(kind)


def _body_point(sim, pose, body: str, side: str, tool_scale: float) -> tuple[np.ndarray, float]:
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


def arm_object(sim, prov: Provocation, steps: list[list[float]], holding: bool, sample_dt: float,
               tool_scale: float) -> dict[str, str]:
    """Place (or send moving) a foreign object of ``prov`` where the move's ``steps`` will meet it.

    Returns the object's attributes for the labels (size, hardness, weight).
    """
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
        direction = motion_direction(steps)
        if holding and _motion_vertical(steps):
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


def _motion_vertical(steps) -> bool:
    d = motion_direction(steps)
    return abs(d[2]) > 0.7


def motion_direction(steps) -> np.ndarray:
    """The unit vector from the first increment of a move to its last (zero for no motion)."""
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


class Faults:
    """The trainer's part of :class:`~cell.sim.scene.SimCell` (see the module doc)."""

    def park(self, ob: Obstacle) -> None:
        k = self.obstacles.index(ob)
        pos = (PARK[0] + 0.3 * k, PARK[1] - 1.0, PARK[2])
        self._p(p.resetBasePositionAndOrientation, ob.body, pos, (0, 0, 0, 1))
        self._p(p.resetBaseVelocity, ob.body, (0, 0, 0), (0, 0, 0))
        self._p(p.changeConstraint, ob.cid, jointChildPivot=pos, maxForce=1000)

    def place_obstacle(self, ob: Obstacle, pos, *, hold_force: float, stiffness: float | None,
                       damping: float | None, mass: float, velocity=(0.0, 0.0, 0.0)) -> None:
        self._p(p.resetBasePositionAndOrientation, ob.body, pos, (0, 0, 0, 1))
        self._p(p.resetBaseVelocity, ob.body, velocity, (0, 0, 0))
        self._p(p.changeDynamics, ob.body, -1, mass=mass, lateralFriction=0.5)
        if stiffness is not None:
            self._p(p.changeDynamics, ob.body, -1, contactStiffness=stiffness, contactDamping=damping)
        self._p(p.changeConstraint, ob.cid, jointChildPivot=pos, maxForce=hold_force)
        self.active_obstacle = ob
        self.obstacle_path = (np.array(pos, dtype=float), np.array(velocity, dtype=float), hold_force)

    def provoke(self, kind: str, **params: Any) -> None:
        """Arm a provoked error for the next operation (see the module doc)."""
        self.provocation = Provocation.make(kind, **params)

    def present_part(self, offset: tuple[float, float] = (0.0, 0.0), feeder: str = "feeder-1") -> None:
        """Put the part on ``feeder``'s nest, ``offset`` (m, cell x/y) off its centre (a
        misplaced part), and let it settle.

        >>> from cell.sim import SimCell
        >>> cell = SimCell(seed=0); cell.reset(); cell.present_part()
        >>> cell.discrete("part-in-feeder", "feeder-1")
        True
        >>> cell.close()
        """
        if feeder != "feeder-1":
            raise ValueError(f"the simulated cell presents parts in feeder-1 only, not '{feeder}'")
        self.put_part_in_feeder(offset)
        self.step(8)

    def supply(self, feeder: str) -> bool:
        """Refill ``feeder`` when its supply is due (a ``feeder-empty`` provocation's
        ``refill_after``); True when it has stock."""
        due = self.feeder_refill_at.get(feeder)
        if due is not None and self.sim_time >= due:
            del self.feeder_refill_at[feeder]
            self.refill(feeder)
        return self.feeder_stock.get(feeder, 0) > 0

    def refill(self, feeder: str = "feeder-1", parts: int = 20) -> None:
        """Put ``parts`` parts in ``feeder``'s stock (the supply, or the operator's hands)."""
        if feeder not in self.feeder_stock:
            raise ValueError(f"no feeder '{feeder}' (known: {', '.join(self.feeder_stock)})")
        self.feeder_stock[feeder] = int(parts)
        self.feeder_refill_at.pop(feeder, None)

    def put_on_wrist(self, tool: str) -> None:
        """Put ``tool`` on the wrist by hand, the others back in their places (the trainer
        leaves a wrong gripper on the robot); the tool sensor then reads ``tool``."""
        if tool not in self.tools:
            raise ValueError(f"unknown tool '{tool}' (known: {', '.join(self.tools)})")
        self._detach_tool()
        self._settle_tools()
        self._attach_tool(tool)
        self._set_fingers(tool, FINGER_OPEN)
        self.fingers_closed = False

    def arm_for_move(self, provocation: Any, target: list[float] | None = None, *, speed: float = 1.0,
                     operation: str = "move") -> dict[str, Any]:
        """Arm a provoked error for the next commanded move (to mount pose ``target``).

        ``provocation`` is a :class:`Provocation` or a kind name. An
        object is placed (or sent moving) where the planned increments of the move
        from the commanded pose to ``target`` will meet it; ``slippage`` makes the
        part slip a few samples into the move; ``missing-part`` empties the feeder's
        nest; ``feeder-empty`` empties its nest and its stock (``refill_after``: simulated
        seconds until its supply refills it; none: only the operator will); ``misplaced-part`` puts the part off its nest; ``wrong-tool`` puts
        another gripper on the wrist. Returns what was armed (for the trainer's log).
        :meth:`clear_provocations` takes it away again.
        """
        prov = Provocation.make(provocation) if isinstance(provocation, str) else provocation
        prov = prov.resolved(self.rng, operation)
        out: dict[str, Any] = {"provoke": prov.kind, "params": prov.as_dict()}
        if prov.is_object:
            if target is None:
                raise ValueError(f"provocation {prov.kind}: the move's target pose is needed")
            start = list(fk(*self.commanded))
            steps = self.server.plan(start, list(target), speed)
            out["object"] = arm_object(self, prov, steps, self.grasped is not None,
                                        self.dt * self.steps_per_sample, self.tips_below_mount() / TOOL_LENGTH)
        elif prov.kind == "slippage":
            self.slip_at = int(self.rng.integers(2, 8))
        elif prov.kind == "missing-part":
            self.feeder_part["feeder-1"] = False
        elif prov.kind == "feeder-empty":
            feeder = str(prov.params.get("feeder", "feeder-1"))
            if feeder not in self.feeder_stock:
                raise ValueError(f"no feeder '{feeder}' (known: {', '.join(self.feeder_stock)})")
            self.feeder_stock[feeder] = 0
            self.feeder_part[feeder] = False
            refill = prov.params.get("refill_after")
            if refill is not None:
                self.feeder_refill_at[feeder] = self.sim_time + float(refill)
            out["feeder"] = feeder
        elif prov.kind == "misplaced-part":
            self.present_part((float(prov.params.get("dx", 0.028)), float(prov.params.get("dy", 0.0))))
        elif prov.kind == "wrong-tool":
            tool = str(prov.params.get("tool") or next(t for t in self.tools if t != self.tool_on_wrist))
            self.put_on_wrist(tool)
            out["tool"] = tool
        else:
            raise ValueError(f"provocation {prov.kind} cannot be armed for a supervised move")
        return out

    def clear_provocations(self) -> None:
        """Take away what :meth:`arm_for_move` armed that is still there: a provoked object
        is parked (it has passed, or the operator removed it), a pending slip is cancelled."""
        if self.active_obstacle is not None:
            self.park(self.active_obstacle)
            self.active_obstacle = None
            self.obstacle_path = None
        self.slip_at = None

    def inject_fault(self, kind: str, **params: Any) -> None:
        """Switch on a device fault until :meth:`clear_faults` (kinds in ``FAULT_KINDS``).

        ``controller-not-answering``, ``controller-late`` (``delay_s``) and
        ``connection-lost`` act on the operational server's link (``server=
        "monitor"`` for the low-level monitor's); ``ft-dropout``, ``ft-frozen``,
        ``ft-saturated``, ``ft-nan`` corrupt the F/T signal from sample
        ``from_sample`` (default 0) of every move; ``sensor-stuck`` pins a
        discrete sensor (``sensor``, ``value``, optional ``device``);
        ``gripper-not-closing`` makes close commands leave the fingers open.
        """
        if kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault kind '{kind}' (known: {', '.join(FAULT_KINDS)})")
        target = self.monitor if params.get("server") == "monitor" else self.server
        if kind == "controller-not-answering":
            target.faults.not_answering = True
        elif kind == "controller-late":
            target.faults.delay_s = float(params.get("delay_s", 0.05))
        elif kind == "connection-lost":
            target.faults.disconnected = True
        elif kind == "sensor-stuck" and "sensor" not in params:
            raise ValueError("sensor-stuck needs sensor= (and value=)")
        self.faults.kinds[kind] = dict(params)

    def clear_faults(self) -> None:
        self.faults.kinds.clear()
        self.server.faults.clear()
        self.monitor.faults.clear()


