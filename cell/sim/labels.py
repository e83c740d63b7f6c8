"""Ground truth of an episode, from what really happened in the simulation.

The labels use the attribute names and values of the paper's Tables II and IV
(``kb/domains/*.yaml``), so one episode serves flat and hierarchical learning:

- ``behavior`` normal | failure; ``phase`` (normal runs: where the window was
  taken) initial | middle | terminal;
- ``failure_type``: for approach-grasp and transfer collision | fr_collision |
  obstruction; for approach-ungrasp (Table II) collision | obstruction with
  ``collision_type`` part | tool | front;
- ``affected_body`` part | tool | tool_tubes | fingers, ``tool_region`` front |
  right | left | back | bottom, ``fingers_region`` left | right | both,
  ``bottom_subregion`` front | middle | back (Fig. 18);
- ``obj_size`` small | large, ``obj_hardness`` soft | hard, ``obj_weight`` low | high;
- ``part_status`` ok | moved | lost (operations that carry a part);
- ``exception``: provoked exceptions a discrete sensor reveals (missing-part,
  wrong-tool, misplaced-part, defective-part, slippage) or a system fault.

How each is decided (documented so a user can check a label by hand):

- a *contact* is one of a robot-side body (tool palm, tubes, fingers, grasped
  part) with anything else, above 1 N;
- ``affected_body``: the body with the largest summed contact force;
- ``obstruction``: at the end of the episode (the robot holding its last
  increment) it still presses on something with more than 100 N in each of the
  last four samples: it ran into something that did not give way; otherwise ``fr_collision`` when the force-weighted contact
  normal is within 50° of the direction of motion (the robot's leading face hit
  it), else ``collision``;
- regions: the force-weighted contact point in the tool frame (+x front, +y left,
  -z bottom), relative to the palm's centre, by its dominant axis;
- ``part_status``: lost if the part left the fingers, moved if it ended more
  than 3 mm or 0.05 rad from where it was grasped, else ok.

The flat label is the UCI class: approach-ungrasp ``normal``, ``collision``,
``obstruction`` (LP4); the others ``normal``, ``collision``, ``fr_collision``,
``obstruction`` (LP1). Non-force exceptions give their own name
(``missing_part`` ...). ``paper_label`` gives the paper's seven
approach-ungrasp classes.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from .geometry import PART_BELOW_TIPS, PART_HALF

__all__ = ["label_episode"]

CONTACT_MIN = 1.0
FAILURE_MIN = 15.0     # a graze below this peak force is not a failure (nor seen by the guard)
OBSTRUCTION_FORCE = 100.0
FRONT_ANGLE = math.radians(50)


def _region(local: np.ndarray, centre: np.ndarray, half: np.ndarray) -> str:
    rel = (local - centre) / half
    axis = int(np.argmax(np.abs(rel)))
    if axis == 2:
        return "bottom" if rel[2] < 0 else "back"  # a hit on the top counts with the back (where the tubes are)
    if axis == 0:
        return "front" if rel[0] > 0 else "back"
    return "left" if rel[1] > 0 else "right"


def label_episode(sim, operation: str, provocation, motion_dir: np.ndarray, *, holding: bool,
                  other_moved: float, object_attrs: dict[str, str] | None) -> dict[str, Any]:
    """The labels of the episode just run on ``sim`` (see the module doc).

    Returns ``{"attributes": {...}, "label": str, "paper_label": str|None,
    "onset": int|None, "contacts": [...]}``.
    """
    events = [e for e in sim.contact_log if e.force > CONTACT_MIN]
    attrs: dict[str, str] = {}
    onset = None
    exception = None
    if provocation is not None and not provocation.is_object:
        exception = provocation.kind
    summary: list[dict] = []
    if events and max(e.force for e in events) < FAILURE_MIN:
        events = []
    if events:
        onset = min(e.sample for e in events)
        _label_contact_failure(sim, events, motion_dir, attrs)
        if object_attrs:
            attrs.update(object_attrs)
        summary = [{"sample": e.sample, "body": e.body, "other": e.other, "force": round(e.force, 2)} for e in events[:50]]
    else:
        attrs["behavior"] = "normal"
    if exception is not None:
        attrs["exception"] = exception
        if attrs["behavior"] == "normal":
            attrs["behavior"] = "failure"
    if holding:
        attrs["part_status"] = _part_status(sim)
    if operation == "transfer":
        # the Transfer domain has no tubes and no bottom sub-regions: the tubes are part of the tool
        if attrs.get("affected_body") == "tool_tubes":
            attrs["affected_body"] = "tool"
        attrs.pop("bottom_subregion", None)
    label, paper = _flat_and_paper_labels(operation, attrs, exception)
    return {"attributes": attrs, "label": label, "paper_label": paper, "onset": onset, "contacts": summary}


def _body_key(event) -> str:
    return "fingers" if event.body.endswith("finger") else event.body


def _failure_type(sim, events, motion_dir: np.ndarray, normal: np.ndarray) -> str:
    """obstruction, fr_collision or collision (see the module doc)."""
    n = np.linalg.norm(normal)
    head_on = False
    if n > 1e-9 and np.linalg.norm(motion_dir) > 1e-9:
        # the normal points onto the robot-side body: head-on means against the motion
        cosang = float(np.dot(-normal / n, motion_dir / np.linalg.norm(motion_dir)))
        head_on = cosang > math.cos(FRONT_ANGLE)
    last = max(e.sample for e in sim.contact_log) if sim.contact_log else -1
    end = sim.sample_index - 1
    per_sample: dict[int, float] = {}
    for e in events:
        per_sample[e.sample] = per_sample.get(e.sample, 0.0) + e.force
    tail = [per_sample.get(i, 0.0) for i in range(end - 3, end + 1)]
    if last >= end - 1 and min(tail) > OBSTRUCTION_FORCE:
        return "obstruction"
    if head_on:
        return "fr_collision"
    return "collision"


def _label_contact_failure(sim, events, motion_dir: np.ndarray, attrs: dict[str, str]) -> None:
    """A failure seen in the contacts: its type, the affected body and the region hit."""
    by_body: dict[str, float] = {}
    for e in events:
        key = _body_key(e)
        by_body[key] = by_body.get(key, 0.0) + e.force
    body = max(sorted(by_body), key=lambda k: by_body[k])
    mine = [e for e in events if _body_key(e) == body]
    w = np.array([e.force for e in mine])
    normal = np.average(np.array([e.normal for e in mine]), axis=0, weights=w)
    local = np.average(np.array([e.local for e in mine]), axis=0, weights=w)
    attrs["behavior"] = "failure"
    attrs["failure_type"] = _failure_type(sim, events, motion_dir, normal)
    attrs["affected_body"] = "fingers" if body in ("left_finger", "right_finger") else body
    _label_region(sim, events, local, attrs)


def _label_region(sim, events, local: np.ndarray, attrs: dict[str, str]) -> None:
    """Where on the affected body the force-weighted contact point lies (tool frame)."""
    scale = sim.tips_below_mount() / 0.13
    # contact points are in the tool's centre-of-mass frame (PyBullet's base
    # frame), which sits 3 cm (scaled) below the mount point, at the palm's centre
    com = np.array([0.0, 0.0, -0.03]) * scale
    palm_centre = np.array([0.0, 0.0, -0.03]) * scale - com
    palm_half = np.array([0.03, 0.05, 0.03]) * scale
    if attrs["affected_body"] in ("tool", "tool_tubes"):
        region = _region(local, palm_centre, palm_half)
        attrs["tool_region"] = region
        if region == "bottom":
            attrs["bottom_subregion"] = "front" if local[0] > 0.01 else ("back" if local[0] < -0.01 else "middle")
    elif attrs["affected_body"] == "fingers":
        left = _finger_force(events, "left_finger")
        right = _finger_force(events, "right_finger")
        total = left + right
        attrs["fingers_region"] = "both" if min(left, right) > 0.25 * total else ("left" if left > right else "right")
    else:
        part_centre = np.array([0.0, 0.0, -sim.tips_below_mount() - PART_BELOW_TIPS + PART_HALF[2]]) - com
        attrs["part_region"] = _region(local, part_centre, np.array(PART_HALF))


def _part_status(sim) -> str:
    """lost, moved or ok (see the module doc)."""
    if sim.part_lost:
        return "lost"
    d, ang = sim.part_in_gripper()
    return "moved" if (d > 0.003 or ang > 0.05) else "ok"


def _flat_and_paper_labels(operation: str, attrs: dict[str, str], exception: str | None) -> tuple[str, str | None]:
    """The flat (UCI) label and the paper's seven approach-ungrasp classes; sets ``collision_type``."""
    ftype = attrs.get("failure_type")
    if operation == "approach-ungrasp" and ftype is not None:
        if ftype == "fr_collision":
            attrs["failure_type"] = "collision"
            attrs["collision_type"] = "front"
        elif ftype == "collision":
            attrs["collision_type"] = "part" if attrs["affected_body"] == "part" else "tool"
    if ftype is not None:
        label = "collision" if (operation == "approach-ungrasp" and ftype == "fr_collision") else ftype
    elif attrs["behavior"] == "normal":
        label = "normal"
    else:
        label = (exception or "failure").replace("-", "_")
    paper = None
    if operation == "approach-ungrasp":
        ps = attrs.get("part_status", "ok")
        ct = attrs.get("collision_type")
        if attrs["behavior"] == "normal":
            paper = "normal"
        elif attrs.get("failure_type") == "obstruction":
            paper = "obstruction"
        elif ct == "tool":
            paper = "collision_in_tool"
        elif ct in ("part", "front"):
            stem = "collision_in_part" if ct == "part" else "front_collision"
            paper = f"{stem}_part_{'lost' if ps == 'lost' else 'moved'}"
    return label, paper


def _finger_force(events, name: str) -> float:
    """The summed contact force on one finger."""
    return float(sum(e.force for e in events if e.body == name))
