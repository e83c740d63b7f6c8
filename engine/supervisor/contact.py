"""Was the object the robot touched moving? The learned reading of the hold and the probe.

After a guarded move is stopped the robot holds still, then backs off slowly and holds again
(the active probe); the wrist's force/torque sensor records both. The execution monitor's
hand reading of them (:func:`engine.supervisor.monitor.object_motion` and
:func:`~engine.supervisor.monitor.probed_motion`) uses fixed thresholds; their inputs overlap
for the two kinds of object (a still object a head-on push eases off, a moving one met
head-on), and thresholds set by hand on a few hundred runs do not carry over.

This module learns the reading instead, as the paper's learning feeds supervision: the
features of every contact (:data:`FEATURES`: how hard and along which axis the push came at
its onset and over the hold, how it changed, what was left of it as the robot backed away)
are recorded in the diagnosis's ``contact`` record of the journal; the harness records what
really happened beside it. :mod:`engine.campaign.contact` pairs the two for every confirmed
collision with a provoked object of a campaign's journal, grows a CONDIS tree
(:class:`learning.Condis`, the project's own learner) on them and writes its leaves as
rules (``kb/learned/contact-motion.yaml``, shipped). :class:`ContactModel` applies them: the leaf a contact's features reach gives the
``contact-motion`` reading, evidence for the causal links of ``kb/causal.yaml``.
The hand reading stays where the model has nothing to say (no contact, no probe, no
model file).

>>> m = ContactModel({"features": ["force"], "rules": [
...     {"if": {"force": [None, 50.0]}, "then": "moving", "support": 12, "error": 0.1},
...     {"if": {"force": [50.0, None]}, "then": "still", "support": 30, "error": 0.0}]})
>>> m.judge({"force": 80.0}, "transfer")
('still', 2)
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

import numpy as np

__all__ = ["FEATURES", "OPERATIONS", "MODEL_PATH", "OBSTRUCTION_N", "OBSTRUCTION_PRESS_N", "FRONT_COS",
           "GROWING_TREND", "GROWING_PRESS_N", "blocked", "push_type", "push_reason",
           "FRONT_OPERATIONS", "TYPED_OPERATIONS", "end_push", "end_press", "push_cos", "ContactModel", "contact_vector", "hold_onset", "probe_shape",
           "default_model"]

#: The operations a contact is read in (the model's ``operation`` feature is the index).
OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")
#: The contact record's features the model reads, in order (missing ones read -1).
FEATURES = ("operation", "force", "stop_force", "change", "trend", "axis_cos", "push_kept", "turn_cos",
            "lateral_share", "onset_cos", "peak_cos", "rise", "probe_first", "probe_kept", "probe_follow",
            "probe_mid", "probe_hold", "probe_peak")
#: A probe force above this (over the rest reading) still touches the object (N).
FOLLOW_N = 15.0
#: Where the shipped model lives.
MODEL_PATH = Path(__file__).resolve().parents[2] / "kb" / "learned" / "contact-motion.yaml"


#: The labels' obstruction: still pressing this hard at the end (N).
OBSTRUCTION_N = 100.0   # the labels' obstruction: still pressing this hard at the end (cell.sim.labels)
#: What :func:`end_press` must exceed for an obstruction (N): the labels' 100 N, plus a margin
#: for a single push that comes in at a slant to the tool's axis, which :func:`end_press`
#: overstates by up to 41 % (tuning campaigns, seeds 10000 and 20000: 105-115 N serve alike).
OBSTRUCTION_PRESS_N = 110.0
#: A push still growing at the end of the hold (its ``trend``, the change over the hold as a share
#: of its start) ...
GROWING_TREND = 0.5
#: ... that ends the hold above this press (N) and meets the probe's back-off harder than
#: :data:`OBSTRUCTION_PRESS_N` is an obstruction too: a moving object that keeps driving into
#: the gripper while it presses on the part or a finger from the other side, where the pushes
#: partly cancel on the sensor (read again on the diagnoses of the tuning campaigns at seeds
#: 11000, 13000, 17000 and 23000: 3 obstructions read as collisions put right, none put wrong).
GROWING_PRESS_N = 90.0
#: The labels' front collision: the push within 50 degrees of the motion, against it (cell.sim.labels).
FRONT_COS = math.cos(math.radians(50.0))
#: Operations whose failure types tell a front collision from another (approach-ungrasp's do not).
FRONT_OPERATIONS = ("approach-grasp", "transfer")
#: Operations whose failures have a failure type (collision, front collision, obstruction).
TYPED_OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")


def end_push(trace: np.ndarray | None, last: int = 4) -> float | None:
    """The least force over the rest reading in the ``last`` samples of a trace (N)."""
    d = _end_forces(trace, last)
    return None if d is None else float(np.linalg.norm(d, axis=1).min())


def _end_forces(trace: np.ndarray | None, last: int) -> np.ndarray | None:
    """The force of the ``last`` samples of a trace over its rest reading (the first two samples)."""
    if trace is None:
        return None
    tr = np.asarray(trace, dtype=float)
    if tr.ndim != 2 or len(tr) < last + 2 or not np.all(np.isfinite(tr[:, :3])):
        return None
    return tr[-last:, :3] - tr[:2, :3].mean(axis=0)


def blocked(press: float, contact: Mapping[str, Any]) -> bool:
    """Whether a contact is an obstruction: the press at the end of the hold (:func:`end_press`)
    above :data:`OBSTRUCTION_PRESS_N`, or near it and still growing, the probe's back-off meeting
    it harder than that (``contact``: the diagnosis's record, ``trend`` and ``probe_first``).

    >>> blocked(120.0, {}), blocked(97.0, {"trend": 0.8, "probe_first": 165.0}), blocked(97.0, {"trend": 0.1})
    (True, True, False)
    """
    if press > OBSTRUCTION_PRESS_N:
        return True
    trend, first = contact.get("trend"), contact.get("probe_first")
    return (press > GROWING_PRESS_N and isinstance(trend, (int, float)) and trend > GROWING_TREND
            and isinstance(first, (int, float)) and first > OBSTRUCTION_PRESS_N)


def push_type(press: float, axis: float | None, contact: Mapping[str, Any], operation: str | None,
              learned: str | None) -> str | None:
    """The failure type the push reads (obstruction, fr_collision, collision): ``press`` at the
    end of the hold (:func:`end_press`), ``axis`` summed over the contact (:func:`push_cos`);
    None where it cannot tell a front collision from another and the ``learned`` type already
    names a collision."""
    if blocked(press, contact):
        return "obstruction"
    if operation in FRONT_OPERATIONS and isinstance(axis, (int, float)):
        return "fr_collision" if axis >= FRONT_COS else "collision"
    return None if learned in ("collision", "fr_collision") else "collision"


def push_reason(kind: str, press: float, axis: float | None, contact: Mapping[str, Any],
                operation: str | None) -> str:
    """Why the push reads ``kind`` (:func:`push_type`), in words."""
    if kind == "obstruction":
        reason = f"the robot still presses with {press:.0f} N (along and across the tool's axis) at the end of the hold"
        if press <= OBSTRUCTION_PRESS_N:
            reason += (f", still growing, and the back-off meets {float(contact['probe_first']):.0f} N: "
                       "something keeps driving into the gripper")
        return reason
    reason = f"the push falls to {press:.0f} N by the end of the hold: nothing blocks the motion"
    if operation in FRONT_OPERATIONS and isinstance(axis, (int, float)):
        angle = math.degrees(math.acos(max(-1.0, min(1.0, float(axis)))))
        reason += f"; over the contact it pushed {angle:.0f} degrees off the motion's axis (" + (
            "head-on)" if kind == "fr_collision" else "not head-on)")
    return reason


def end_press(trace: np.ndarray | None, last: int = 4) -> float | None:
    """The least, over the ``last`` samples of a trace, of the push along the tool's axis plus
    the push across it (N, over the rest reading).

    The labels' obstruction adds up the pushes on every face the robot presses on
    (``cell.sim.labels``); the sensor measures their vector sum. An object wedged under the
    gripper and against its side presses on the bottom face (along the tool's axis, Fz) and
    on a side face (across it, Fx and Fy) at once: the two add up to what the labels count,
    while the vector's length is only about 70 % of it. A single push reads the same both
    ways when it comes along or across the axis, and up to 41 % more here when it comes in
    at a slant.

    >>> tr = np.zeros((8, 6)); tr[4:, 1] = -51.0; tr[4:, 2] = 50.0
    >>> round(end_press(tr), 1), round(end_push(tr), 1)
    (101.0, 71.4)
    """
    d = _end_forces(trace, last)
    if d is None:
        return None
    return float((np.abs(d[:, 2]) + np.linalg.norm(d[:, :2], axis=1)).min())


def push_cos(trace: np.ndarray | None, direction: np.ndarray | None, contact_n: float = 15.0) -> float | None:
    """The cosine between the motion's ``direction`` and the push summed over every sample
    of a trace in contact (over ``contact_n`` N above the rest reading, its first two samples)
    that pushes against the motion, not along it; -1 when none does.

    The labels' front collision reads the contact normals of the whole episode, each weighted
    by its force (``cell.sim.labels``): the sum of the pushes is that average's sensor twin.
    One sample's axis (the peak's) misreads a contact that turns: a glancing blow whose
    largest sample comes head-on, a head-on push whose peak slides off to the side. A reading
    that pushes the tool along its motion is no push of what it ran into (the arm's recoil
    once stopped against a still object, or a hit from behind): left out, it cannot turn a
    head-on contact into a side one. None without a contact or a direction.

    >>> tr = np.zeros((10, 6)); tr[3:5, :2] = [40.0, 0.0]; tr[5:, :2] = [0.0, 30.0]
    >>> round(push_cos(tr, np.array([1.0, 0.0, 0.0])), 3)
    0.471
    >>> tr[5:, :2] = [-30.0, 5.0]                # the recoil after a head-on stop
    >>> round(push_cos(tr, np.array([1.0, 0.0, 0.0])), 3)
    1.0
    """
    if trace is None or direction is None:
        return None
    tr = np.asarray(trace, dtype=float)
    d = np.asarray(direction, dtype=float)
    if tr.ndim != 2 or len(tr) < 3 or not np.all(np.isfinite(tr[:, :3])) or np.linalg.norm(d) < 1e-9:
        return None
    d = d / np.linalg.norm(d)
    push = tr[:, :3] - tr[:2, :3].mean(axis=0)
    on = push[np.linalg.norm(push, axis=1) > contact_n]
    if not len(on):
        return None
    against = on[on @ d >= 0.0]
    return _cos(against.sum(axis=0), d) if len(against) else -1.0


def mean_rows(a: np.ndarray):
    """``a.mean(axis=0)``: numpy's own sum and division by the count, without its wrapper's cost."""
    return np.add.reduce(a, axis=0) / a.shape[0]


def row_norms(a: np.ndarray) -> np.ndarray:
    """``np.linalg.norm(a, axis=1)`` of a real array: numpy's own squares, sum and root, without
    its wrapper's cost."""
    return np.sqrt(np.add.reduce(a * a, axis=1))


def _cos(v: np.ndarray, d: np.ndarray) -> float:
    n = float(np.linalg.norm(v)) * float(np.linalg.norm(d))
    return float(v @ d / n) if n > 1e-9 else 0.0


def hold_onset(tr: np.ndarray, sample: int, hold_start: int, direction: np.ndarray | None,
               contact_n: float) -> dict:
    """Features of the push from its onset to the end of the hold (``tr``: the move's F/T
    samples, ``sample``: where it was stopped): the push's axis at its onset and at its peak,
    how fast it rose, the peak before the hold (``stop_force``), how far it turned over the
    hold and the share of it across the motion's axis."""
    rest = mean_rows(tr[:2, :3])
    pre = tr[:sample + hold_start, :3] - rest
    mag = row_norms(pre)
    stop = mag[max(sample, 0):sample + hold_start]
    out = {"stop_force": round(float(stop.max()) if len(stop) else 0.0, 2)}
    hold = tr[sample + hold_start:, :3] - rest
    a, b = mean_rows(hold[:3]), mean_rows(hold[-3:])
    out["turn_cos"] = round(_cos(a, b), 3)
    on = np.nonzero(mag > contact_n * 2 / 3)[0]
    if len(on):
        i0 = int(on[0])
        out["rise"] = round(float(np.diff(mag[i0:]).max()) if len(mag) - i0 > 1 else 0.0, 2)
    if direction is None or np.linalg.norm(direction) < 1e-9:
        return out
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    axial = hold @ d
    across = row_norms(hold - np.outer(axial, d))
    total = float(np.abs(axial).mean() + across.mean())
    out["lateral_share"] = round(float(across.mean()) / total, 3) if total > 1e-9 else 0.0
    if len(on):
        out["onset_cos"] = round(_cos(pre[min(int(on[0]) + 1, len(pre) - 1)], d), 3)
        out["peak_cos"] = round(_cos(pre[int(np.argmax(mag))], d), 3)
    return out


def probe_shape(tr: np.ndarray, pt: np.ndarray, backoff: int | None, hold_last: float) -> dict:
    """Features of the probe (``pt``: its F/T samples, the back-off then the holds): how long
    the push followed the robot backing away, and what was left of it midway, at the end of
    the back-off and in the holds, as shares of the push at the end of the hold (``hold_last``)."""
    rest = tr[:2, :3].mean(axis=0)
    mag = np.linalg.norm(pt[:, :3] - rest, axis=1)
    nb = int(backoff or len(mag))
    back = mag[:nb]
    ref = max(float(hold_last), 1e-9)
    out = {"probe_follow": round(float(np.mean(back > FOLLOW_N)) if len(back) else 0.0, 3),
           "probe_peak": round(float(mag.max()) / ref, 3)}
    if len(back) > 3:
        mid = len(back) // 2
        out["probe_mid"] = round(float(np.median(back[mid - 1:mid + 2])) / ref, 3)
    if len(mag) > nb:
        out["probe_hold"] = round(float(np.median(mag[nb:])) / ref, 3)
    return out


#: Shares of the push that mean nothing once the robot no longer touches anything.
_SHARES = ("probe_kept", "probe_mid", "probe_hold", "probe_peak")


def contact_vector(info: Mapping[str, Any], operation: str | None) -> list[float]:
    """The model's input for a contact record (``info``) in ``operation`` (:data:`FEATURES`).
    A probe that starts with no contact (under :data:`FOLLOW_N`) keeps nothing: its shares
    of the push, ratios of sensor noise, read 0."""
    gone = float(info.get("probe_first") or 0.0) < FOLLOW_N
    out = []
    for name in FEATURES:
        v = OPERATIONS.index(operation) if name == "operation" and operation in OPERATIONS else info.get(name)
        if gone and name in _SHARES and v is not None:
            v = 0.0
        out.append(float(v) if isinstance(v, (int, float)) and math.isfinite(float(v)) else -1.0)
    return out


class ContactModel:
    """Learned rules that read a contact as ``moving`` or ``still`` (see the module doc).

    ``spec``: ``{"features": [...], "rules": [{"if": {feature: [lo, hi]}, "then": value,
    "support": n, "error": e}, ...]}``; an interval is ``[lo, hi[`` (None: unbounded). The
    first rule that holds gives the reading. A vote of several trees (``"vote": true``) has
    rules with ``"votes": {value: weight}`` instead of ``then``, one rule of each tree holding
    for any contact: the value with the largest summed weight is the reading (a tie: the first
    value in name order).
    """

    def __init__(self, spec: Mapping[str, Any]) -> None:
        self.features = list(spec.get("features") or FEATURES)
        self.rules = list(spec.get("rules") or [])
        self.vote = bool(spec.get("vote"))
        self.trained = dict(spec.get("trained") or {})
        self._bounds = self._matrix()

    def _matrix(self) -> tuple:
        """The rules' intervals as arrays (one row per rule, one column per feature named):
        a vote of many trees is checked at once, not a rule at a time in Python."""
        names = sorted({f for rule in self.rules for f in rule["if"]})
        col = {f: j for j, f in enumerate(names)}
        shape = (len(self.rules), len(names))
        lo, hi = np.zeros(shape), np.zeros(shape)
        has_lo, has_hi = np.zeros(shape, bool), np.zeros(shape, bool)
        for i, rule in enumerate(self.rules):
            for f, (a, b) in rule["if"].items():
                if a is not None:
                    lo[i, col[f]], has_lo[i, col[f]] = a, True
                if b is not None:
                    hi[i, col[f]], has_hi[i, col[f]] = b, True
        return names, lo, hi, has_lo, has_hi

    def _held(self, x: Mapping[str, float]) -> list[int]:
        """The numbers (from 1) of the rules ``x`` satisfies, in order; a feature ``x`` lacks
        reads -1, and a bound is compared only where the rule sets one (so NaN fails it)."""
        names, lo, hi, has_lo, has_hi = self._bounds
        v = np.array([x.get(f, -1.0) for f in names], dtype=float)
        with np.errstate(invalid="ignore"):
            ok = (~has_lo | (v >= lo)) & (~has_hi | (v < hi))
        return (np.flatnonzero(ok.all(axis=1)) + 1).tolist()

    def judge(self, info: Mapping[str, Any], operation: str | None) -> tuple[str | None, int | None]:
        """``(value, rule number)`` of the rule the contact's features satisfy (of a vote: the
        value voted for and the rule that gave it the most weight); ``(None, None)`` when the
        operation is not one the model knows or no rule holds."""
        if operation not in OPERATIONS:
            return None, None
        x = dict(zip(FEATURES, contact_vector(info, operation)))
        held = iter(self._held(x))
        if not self.vote:
            k = next(held, None)
            return (None, None) if k is None else (str(self.rules[k - 1]["then"]), k)
        tally: dict[str, float] = {}
        strongest: dict[str, tuple[float, int]] = {}
        for k in held:
            for value, w in self.rules[k - 1]["votes"].items():
                tally[str(value)] = tally.get(str(value), 0.0) + float(w)
                if float(w) > strongest.get(str(value), (-1.0, 0))[0]:
                    strongest[str(value)] = (float(w), k)
        if not tally:
            return None, None
        value = sorted(tally, key=lambda v: (-tally[v], v))[0]
        return value, strongest[value][1]

    @classmethod
    def load(cls, path: str | Path) -> "ContactModel":
        import yaml

        with open(path, encoding="utf-8") as fh:
            return cls(yaml.safe_load(fh) or {})


_DEFAULT: list = []


def default_model() -> ContactModel | None:
    """The shipped model (``kb/learned/contact-motion.yaml``), loaded once; None without it."""
    if not _DEFAULT:
        _DEFAULT.append(ContactModel.load(MODEL_PATH) if MODEL_PATH.exists() else None)
    return _DEFAULT[0]
