"""Provoked errors, as in the paper's training (§V-B-1).

"In most cases an object was placed, either in motion or stopped, in the
robot arm motion path." A :class:`Provocation` says what to do to the next
operation; what really happened is labelled afterwards from the simulation
(:mod:`cell.sim.labels`), so a provocation is an intention, not a label.

Kinds (``PROVOKE_KINDS``):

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
same seed gives the same episode.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

__all__ = ["Provocation", "PROVOKE_KINDS", "OBJECT_KINDS", "draw_provocation"]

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
