"""The execution monitor (paper §II-2, Fig. 1): discrete checks of a node and the evidence of a deviation.

:class:`ExecutionMonitor` checks a plan node against the world model through
the monitoring rules: before it runs, the operator's preconditions (grounded
with the node's operands) are asserted as ``condition`` facts with a
``monitor-request``; a ``(sensor NAME VALUE)`` precondition is checked against
the discrete sensors read through the frames just then. After it ran, the
operator's expected sensor readings are compared with the frames; when they
hold, the add/delete effects update the world model, and the intended effects
are confirmed by the monitoring rules. What fails becomes a :class:`Symptom`.

A guarded motion that the low-level monitor stopped leaves evidence in its
force/torque trace, gathered here for the diagnoser: how far outside the
band the breach went over the hold after the stop (:func:`breach_excess`,
for failure confirmation), the motion's direction (:func:`motion_direction`)
and what the hold says of the object met.

**Was the object moving?** The force/torque trace of the interrupted move
alone does not tell a moving object from a still one. After a stop the robot
holds its last increment while the monitor keeps recording, as the paper's
cell could: :func:`object_motion` judges the object from that hold. A still
object is met head-on by the face leading the motion and, the arm held still,
presses back with a steady force; a moving object comes from the side, or
keeps pushing (the force grows) or passes (it falls) while the arm stands
still; a head-on push that falls away over the hold is an object the robot
pushed aside, which stood still. A push strong enough to stop the move that is
gone once the arm holds still is a moving object too: a still object stays
where the arm stopped against it, so what hit the robot went on (it passed, or
knocked the part out of the fingers). The judgement is the ``contact-motion`` reading (``still``,
``moving``, ``none`` without a contact), evidence for the causal links of
``kb/causal.yaml`` and a ``sensor`` fact for the rules; :func:`probed_motion`
revises it with the active probe after the stop (every contact is probed).

These hand thresholds overlap for head-on contacts, so a probed contact is read by
the learned rules of :mod:`engine.supervisor.contact` (:func:`learned_motion`), grown
on the features recorded here (the push's axis at its onset, its rise, how it changed
over the hold, what was left of it as the robot backed away) with the real motion of
the objects of training runs; the hand reading stays in the record (``hand``) and
decides where the model has nothing to say.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import numpy as np

from engine.plans import PlanNode, ground
from engine.supervisor.cellport import MOTIONS
from engine.supervisor.contact import default_model, hold_onset, probe_shape
from engine.supervisor.contact import mean_rows as _mean, row_norms as _norms

__all__ = ["ExecutionMonitor", "Symptom", "object_motion", "probed_motion", "learned_motion", "hold_evidence",
           "breach_excess", "motion_direction"]

log = logging.getLogger(__name__)

#: The hold after a stop: the increments already sent still run for this many samples.
HOLD_START = 4
CONTACT_N = 15.0        # a contact force below this (over the rest reading) is no contact
LATERAL_COS = 0.3       # a contact force this far off the motion's axis comes from the side
CHANGE = 0.1            # the force changing this much (std / mean) while the arm is held still
GAVE_WAY = -0.5         # a head-on push falling by half over the hold: the object was pushed aside
GONE_N = 30.0           # a push this strong at the stop, gone once the arm holds still: the object moved on


def object_motion(trace: np.ndarray | None, sample: int | None, direction: np.ndarray | None
                  ) -> tuple[str | None, dict]:
    """Judge, from the hold after a stop, whether what the robot touched stands still.

    ``trace``: the move's F/T samples (T x 6, from before the motion started);
    ``sample``: where the move was stopped; ``direction``: the motion's unit
    direction, in the sensor's frame (None: not known). Returns ``("still" |
    "moving" | "none" | None, details)``; ``None`` when the hold is too short.

    >>> t = np.zeros((30, 6)); t[12:, 2] = 80.0          # pushed back along the motion, steadily
    >>> object_motion(t, 8, np.array([0.0, 0.0, 1.0]))[0]
    'still'
    >>> t[12:, 2] = np.linspace(80, 200, 18)              # ... and the push keeps growing
    >>> object_motion(t, 8, np.array([0.0, 0.0, 1.0]))[0]
    'moving'
    >>> t[:] = 0.0; t[8:12, 2] = 60.0                     # a hard push at the stop, then nothing
    >>> object_motion(t, 8, np.array([0.0, 0.0, 1.0]))
    ('moving', {'force': 0.0, 'stop_force': 60.0, 'gone': True})
    """
    if trace is None or sample is None:
        return None, {}
    tr = np.asarray(trace, dtype=float)
    if tr.ndim != 2 or tr.shape[1] < 3 or not np.all(np.isfinite(tr[:, :3])):
        return None, {}
    hold = tr[int(sample) + HOLD_START:, :3]
    if len(hold) < 4:
        return None, {}
    # (the sums, means, norms, medians and spread below are numpy's own operations, written
    # out: the same numbers without its wrappers' cost, on the path to the recovery choice)
    rest = _mean(tr[:2, :3])     # before the move gets going: no motion, no contact
    push = hold - rest
    mag = _norms(push)
    first = float(_mean(mag[:3]))
    if first < CONTACT_N and float(mag.max()) < CONTACT_N:
        stop = tr[max(int(sample), 0):int(sample) + HOLD_START, :3] - rest
        peak = float(_norms(stop).max()) if len(stop) else 0.0
        if peak >= GONE_N:
            # Hard enough to stop the move, yet nothing touches the arm held still: a still
            # object stays where the arm stopped against it, so this one went on.
            return "moving", {"force": round(first, 2), "stop_force": round(peak, 2), "gone": True}
        return "none", {"force": round(first, 2), "stop_force": round(peak, 2)}
    med = _median(mag)
    kept = mag[mag >= 0.2 * med] if med > CONTACT_N else mag   # a contact flickering off for one sample
    km = _mean(kept)
    spread = kept - km
    change = float(np.sqrt(np.add.reduce(spread * spread) / len(kept)) / max(float(km), 1e-9))
    k0 = _mean(kept[:3])
    trend = float((_mean(kept[-3:]) - k0) / max(float(k0), 1e-9))
    info = {"force": round(first, 2), "change": round(change, 3), "trend": round(trend, 3),
            "push_kept": round(float(mag[-4:].min()) / max(first, 1e-9), 3),
            "hold_last": round(_median(mag[-3:]), 2)}
    info.update(hold_onset(tr, int(sample), HOLD_START, direction, CONTACT_N))
    lateral = False
    if direction is not None and np.linalg.norm(direction) > 1e-9:
        mean = _mean(push[:3])
        n = float(np.linalg.norm(mean))
        cos = float(mean @ np.asarray(direction, dtype=float) / (n * float(np.linalg.norm(direction)))) \
            if n > 1e-9 else 0.0
        info["axis_cos"] = round(cos, 3)
        lateral = cos < LATERAL_COS
    if lateral:
        return "moving", info           # met from the side: it came across the path
    if trend < GAVE_WAY:
        return "still", info            # met head-on and pushed aside: it gave way, it did not come
    return ("moving" if change > CHANGE else "still"), info


def _median(a: np.ndarray) -> float:
    """``np.median`` of a 1-D array of finite numbers: the middle one, or the mean of the two."""
    v = sorted(a.tolist())
    n = len(v)
    return v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2


PROBE_CONTACT_N = 15.0  # a force below this (over the rest reading) at the probe's start: no contact
PROBE_KEPT = 0.6        # a push keeping this share of its force while the robot backs away follows it


def probed_motion(trace: np.ndarray | None, probe: Mapping | None, judged: str, info: dict
                  ) -> tuple[str, dict]:
    """Revise the hold's judgement (:func:`object_motion`) with the active probe after it:
    the robot backed off slowly along the reverse motion and held still there.

    A still object stays where it was met: as the robot backs away, its push relaxes (a
    soft object springs back, a hard one lets go at once). A contact that keeps its force
    while the robot backs away is something that follows the robot and keeps pushing: a
    moving object. A push that relaxes or is gone says nothing new (a still object left
    behind, or a moving one that passed): the hold's judgement stands.

    >>> t = np.zeros((20, 6)); t[8:, 2] = 80.0
    >>> p = {"trace": np.zeros((12, 6))}; p["trace"][:, 2] = 78.0      # it followed
    >>> probed_motion(t, p, "still", {"axis_cos": 0.99})[0]
    'moving'
    >>> p["trace"][:, 2] = np.linspace(80.0, 20.0, 12)                 # it stayed behind
    >>> probed_motion(t, p, "still", {"axis_cos": 0.99})[0]
    'still'
    """
    info = dict(info)
    pt = None if probe is None else probe.get("trace")
    if trace is None or pt is None:
        return judged, info
    tr = np.asarray(trace, dtype=float)
    pt = np.asarray(pt, dtype=float).reshape(-1, 6)
    if len(pt) < 5 or len(tr) < 2 or not np.all(np.isfinite(pt[:, :3])):
        return judged, info
    rest = tr[:2, :3].mean(axis=0)
    mag = np.linalg.norm(pt[:, :3] - rest, axis=1)
    first, last = float(np.median(mag[:3])), float(np.median(mag[-3:]))
    kept = last / first if first > 1e-9 else 0.0
    info.update(hold=judged, probe_first=round(first, 2), probe_last=round(last, 2), probe_kept=round(kept, 3))
    info.update(probe_shape(tr, pt, probe.get("backoff_samples"), float(info.get("hold_last") or first)))
    verdict = "moving" if first > PROBE_CONTACT_N and kept >= PROBE_KEPT else judged
    info["probe"] = verdict
    return verdict, info


def learned_motion(judged: str, contact: dict, operation: str | None, model: Any = None) -> str:
    """The learned reading of a probed contact (:class:`~engine.supervisor.contact.ContactModel`,
    the shipped one unless ``model`` is given) in place of the hand reading ``judged``, which
    ``contact`` keeps (``hand``), with the rule that read it (``learned_rule``); the hand
    reading stands where the model has no rule for the contact."""
    model = model if model is not None else default_model()
    if model is None or "probe_first" not in contact:
        return judged
    value, rule = model.judge(contact, operation)
    if value not in ("still", "moving"):
        return judged
    contact.update(hand=judged, learned_rule=rule, probe=value)
    return value


def hold_evidence(symptom: "Symptom") -> tuple[dict[str, str], dict]:
    """The symptom's sensors with the ``contact-motion`` reading that the hold after the stop
    (:func:`object_motion`) and the probe (:func:`probed_motion`) give, and their details
    (the diagnosis's ``contact`` record; ``push_kept``: the share of the push left at the
    end of the hold, which a part sliding in the fingers lowers)."""
    sensors, contact = dict(symptom.sensors), {}
    if symptom.kind == "deviation" and symptom.trace is not None:
        if symptom.hold is not None:   # read before the probe, from the same trace and direction
            judged, contact = symptom.hold[0], dict(symptom.hold[1])
        else:
            judged, contact = object_motion(symptom.trace, (symptom.breach or {}).get("sample"), symptom.direction)
        if symptom.probe is not None and judged in ("still", "moving"):
            judged, contact = probed_motion(symptom.trace, symptom.probe, judged, contact)
            judged = learned_motion(judged, contact, symptom.operation)
        if judged is not None:
            sensors["contact-motion"] = judged
    return sensors, contact


def breach_excess(band: Any, trace: np.ndarray | None, breach: Mapping | None, *, hold: int = HOLD_START + 3
                  ) -> float | None:
    """How far a band breach went outside the band, in the band's standard deviations, at
    its worst from the breach sample through the first samples of the hold after the stop.

    Sensor noise puts one sample just past the band and the next back inside; a contact
    keeps the force outside while the arm stops and holds still (failure confirmation,
    paper II-3). None when the breach is not of the band's profile.
    """
    b = breach or {}
    if band is None or b.get("kind") != "profile" or b.get("channel") not in band.channels:
        return None
    s = int(b.get("sample") or 0)
    row = min(s, len(band.std) - 1)
    std0 = float(band.std[row, band.channels.index(b["channel"])])
    worst = float(b.get("amount") or 0.0) / std0 if std0 > 0 else None
    if trace is None or worst is None:
        return worst
    tr = np.asarray(trace, dtype=float)
    for i in range(s, min(len(tr), s + hold + 1)):
        r = min(i, len(band.std) - 1)
        for c, ch in enumerate(band.channels):
            if c >= tr.shape[1] or not np.isfinite(tr[i, c]):
                continue
            out = max(float(band.low[r, c]) - tr[i, c], tr[i, c] - float(band.high[r, c]), 0.0)
            sd = float(band.std[r, c])
            if sd > 0:
                worst = max(worst, out / sd)
    return worst


def motion_direction(port: Any, node: PlanNode) -> np.ndarray | None:
    """The unit direction of ``node``'s motion (cell frame), from where its move started to
    its taught target, as the port commanded them; None when that is not known."""
    how = MOTIONS.get(node.operator)
    starts = getattr(port, "_starts", None)
    if how is None or how[0] != "move" or not starts or node.id not in starts:
        return None
    try:
        target = np.asarray(port.pose_of(node.operands.get(how[1]), how[2]), dtype=float)
        start = np.asarray(starts[node.id], dtype=float)
    except Exception:   # a pose the port cannot give: no direction
        return None
    d = target[:3] - start[:3]
    n = float(np.linalg.norm(d))
    if n < 1e-6:
        return None
    q = float(start[3]) if len(start) > 3 else 0.0
    c, s_ = np.cos(-q), np.sin(-q)      # into the tool's (the sensor's) frame
    return np.array([c * d[0] - s_ * d[1], s_ * d[0] + c * d[1], d[2]]) / n


@dataclass
class Symptom:
    """What monitoring saw. ``kind``: deviation | fault | precondition | effect."""

    kind: str
    node: PlanNode
    operation: str | None
    breach: dict | None = None
    fault: str | None = None              # taxonomy node of a ControllerFault
    message: str = ""
    unmet: list[tuple] = field(default_factory=list)
    trace: np.ndarray | None = None
    window: np.ndarray | None = None
    sensors: dict[str, str] = field(default_factory=dict)
    clips_episode: str | None = None      # the episode name the monitoring rules gave it
    excess_sigma: float | None = None     # a band breach's size in the band's standard deviations
    direction: np.ndarray | None = None   # the interrupted motion's unit direction (sensor frame)
    probe: dict | None = None             # the active probe after the stop (FramePort.probe)
    hold: tuple | None = None             # object_motion's reading of the hold, when already made
    firings: list[Any] = field(default_factory=list)  # of the check that found it

    def detection(self) -> dict:
        """How it was detected, for the report: the breach, the unmet literals, or the fault."""
        return dict(self.breach) if self.breach else (
            {"unmet": [" ".join(u) for u in self.unmet]} if self.unmet else
            {"fault": self.fault, "message": self.message})


class ExecutionMonitor:
    """Discrete monitoring of plan nodes through the monitoring rules and the frames.

    Parameters
    ----------
    kb : the ``KnowledgeBase`` (its taxonomy names the system faults).
    engine : the CLIPS engine with the monitoring rules loaded.
    world : the supervisor's :class:`~engine.supervisor.world.WorldModel`.
    port : the :class:`~engine.supervisor.cellport.CellPort` the sensors are read through.
    say : ``f(kind, text, **data)``, the supervisor's readable account.
    record : ``f(kind, node, episode=None, **data)``, the supervisor's journal record.
    """

    def __init__(self, kb: Any, engine: Any, world: Any, port: Any, *, say: Callable, record: Callable) -> None:
        self.kb = kb
        self.engine = engine
        self.world = world
        self.port = port
        self._say = say
        self._rec = record

    def read_sensors(self) -> dict[str, str]:
        """Read the discrete sensors through the port; the world model follows them."""
        readings = self.port.sensors()
        self.world.sync_sensors(readings)
        return readings

    def conditions(self, node: PlanNode, literals: list[tuple], kind: str) -> list[tuple[str, dict]]:
        """The ``condition`` facts for ``node``'s ground ``literals`` (unbound ones are not checked)."""
        out = []
        for lit in literals:
            holds = "TRUE"
            if lit and lit[0] == "not":
                holds, lit = "FALSE", tuple(lit[1:])
            if not lit or any(str(a).startswith("?") for a in lit):
                log.debug("node %s: %s literal %s has unbound variables; not checked", node.id, kind, lit)
                continue
            out.append(("condition", {"node": node.id, "kind": kind, "relation": lit[0],
                                      "args": list(lit[1:]), "holds": holds}))
        return out

    def check(self, node: PlanNode, op: Any, phase: str) -> Symptom | None:
        """Discrete monitoring through the monitoring rules (``phase`` before: the preconditions,
        after: the intended effects); a Symptom when a literal fails."""
        eng = self.engine
        if phase == "before":
            lits = [ground(l, node.operands) for l in op.preconditions]
            kind = "precondition"
        else:
            lits = list(node.intended_effects) or [ground(l, node.operands) for l in op.intended_effects]
            kind = "intended-effect"
        conds = self.conditions(node, lits, kind)
        if not conds:
            return None
        if phase == "before" and any(c[1]["relation"] == "sensor" for c in conds):
            # A (sensor NAME VALUE) precondition is checked against the cell as it is now,
            # read through the frames (a tool changed by hand since the last reading).
            self.read_sensors()
        eng.assert_facts(conds + [("monitor-request", {"node": node.id, "phase": phase})])
        eng.clear_firings()
        eng.run()
        firings = list(eng.firings)
        mine = [f for f in eng.facts("deviation") if str(f.get("node")) == node.id]
        devs = [f for f in mine if f.get("kind") == kind]
        signal = [f for f in mine if f.get("kind") == "signal"]
        # The conditions were only for this check.
        idx = [f["__index"] for f in eng.facts("condition") if str(f.get("node")) == node.id]
        if idx:
            eng.retract(idx)
        if signal and node.is_primitive:
            # The monitoring rules saw a signal-health reading go bad (a late controller, a
            # force/torque signal that dropped out): a system fault, whatever the literals say.
            return self._signal_symptom(node, signal[0], firings)
        if signal:
            # An operation or task does not drive the devices itself: its primitives, where
            # the signals are watched, will see the fault; this node's copy is dropped.
            self.world.clear_episode([str(f.get("episode")) for f in signal])
        if not devs:
            return None
        unmet = [tuple(str(x) for x in (d.get("literal") or [])) for d in devs]
        sensors = self.world.sensors()
        shown = [f"{u[1]}={u[2]} (reads {sensors.get(u[1], 'nothing')})" if len(u) == 3 and u[0] == "sensor"
                 else " ".join(u) for u in unmet]
        self._say("monitor", f"{node.id}: {kind} not met: " + "; ".join(shown), node=node.id)
        return Symptom(kind="precondition" if phase == "before" else "effect", node=node,
                       operation=node.operator, unmet=unmet, sensors=sensors,
                       message=f"{kind} not met", clips_episode=str(devs[0].get("episode")),
                       firings=firings)

    def _signal_symptom(self, node: PlanNode, dev: dict, firings: list) -> Symptom:
        episode = str(dev.get("episode"))
        tax = self.kb.taxonomy
        named = [str(f.get("failure")) for f in self.engine.facts("diagnosis")
                 if str(f.get("episode")) == episode and str(f.get("failure")) in tax
                 and tax[str(f["failure"])].family == "system-fault"]
        fault = max(named, key=lambda n: tax[n].level) if named else None
        literal = " ".join(str(a) for a in dev.get("literal") or [])
        self._say("fault", f"{node.id}: signal health: {literal}", node=node.id)
        return Symptom(kind="fault", node=node, operation=node.operator, fault=fault,
                       message=f"signal health {literal}", sensors=self.world.sensors(),
                       clips_episode=episode, firings=firings)

    def _stuck_sensor(self, node: PlanNode, sensors: dict[str, str], ex: Any) -> Symptom | None:
        """A device that says it did what it was told while its sensor says otherwise:
        the sensor is suspect (the feeder answers that it fed a part, part-in-feeder says none)."""
        answer = (ex.data.get("answer") if ex is not None else None) or {}
        if node.operator == "feed-part" and answer.get("ok") and answer.get("value") is True \
                and sensors.get("part-in-feeder") == "false":
            self._say("fault", f"{node.id}: the feeder reports a part fed, part-in-feeder reads false", node=node.id)
            return Symptom(kind="fault", node=node, operation=node.operator, fault="discrete-sensor-stuck",
                           message="FEED answered ok (a part presented) but part-in-feeder reads false",
                           sensors=sensors)
        return None

    def confirm_effects(self, node: PlanNode, op: Any, ex: Any) -> Symptom | None:
        """Read the sensors the operator names; apply its effects when they agree; confirm the
        intended effects. ``ex`` is the last primitive's :class:`~engine.supervisor.cellport.Execution`."""
        sensors = self.read_sensors()
        if node.is_primitive:
            stuck = self._stuck_sensor(node, sensors, ex)
            if stuck is not None:
                return stuck
        expected = [(e.sensor, ground((str(e.value),), node.operands)[0]) for e in getattr(op, "sensors", []) or []]
        wrong = [(s, v, sensors.get(s)) for s, v in expected if sensors.get(s) is not None and sensors.get(s) != v]
        measured = (ex.data.get("calibration") if ex is not None and node.is_primitive else None) or None
        if measured is not None:
            self._rec("calibration", node, **measured)
            self._say("calibrate", f"{node.id}: {measured.get('message')}", node=node.id)
        # The device measured that the action did not achieve its effect (no part seated
        # where it was to be calibrated): the effects are not applied, the check below fails.
        refused = node.is_primitive and ex is not None and ex.data.get("effects") is False
        if not wrong and not refused:
            self.world.apply([ground(l, node.operands) for l in op.add],
                             [ground(l, node.operands) for l in op.delete])
        elif wrong:
            self._say("monitor", f"{node.id}: sensors disagree: "
                      + ", ".join(f"{s}={got} (expected {v})" for s, v, got in wrong), node=node.id)
        return self.check(node, op, "after")

    def resumable(self, node: PlanNode, stage: int) -> bool:
        """Whether the world model still holds the preconditions of the first primitive of
        ``node``'s stage ``stage`` (after a recovery, before resuming there)."""
        stages = node.stages()
        if stage >= len(stages):
            return True
        first = next((n for n in stages[stage][0].walk() if n.is_primitive), None)
        op = self.kb.operators.get(first.operator) if first is not None else None
        if op is None:
            return True
        for lit in (ground(l, first.operands) for l in op.preconditions):
            positive = not (lit and lit[0] == "not")
            lit = tuple(lit if positive else lit[1:])
            if not lit or lit[0] == "sensor" or any(str(a).startswith("?") for a in lit):
                continue
            if self.world.holds(lit) != positive:
                return False
        return True

    def say_stopped(self, node: PlanNode, ex: Any) -> None:
        """Say why the low-level monitor stopped ``node``'s move (a band breach, a condition) or its fault."""
        if ex.kind == "deviation":
            b = ex.breach or {}
            if b.get("kind") == "condition":
                self._say("deviation", f"{node.id}: condition {b.get('name')} held at sample {b.get('sample')} "
                          f"({b.get('channel')} {float(b.get('value') or 0):.1f} > {b.get('high')}); move stopped",
                          node=node.id)
            else:
                self._say("deviation", f"{node.id}: {b.get('channel')} left the band at sample {b.get('sample')} "
                          f"(by {float(b.get('amount') or 0):.2f}); move stopped", node=node.id)
        else:
            self._say("fault", f"{node.id}: {ex.fault}: {ex.message}", node=node.id)

    def hold(self, ex: Any, direction: Any) -> tuple[str | None, dict]:
        """The hold after ``ex``'s stop read by :func:`object_motion` (made once per stop: the
        probe's choice and the diagnosis's evidence both start from it, ``Symptom.hold``)."""
        return object_motion(ex.trace, (ex.breach or {}).get("sample"), direction)

    def probe(self, node: PlanNode, ex: Any, direction: Any, hold: tuple | None = None) -> dict | None:
        """Probe the contact that stopped a guarded move when the hold after the stop found one
        (still or moving): a hand pushing an object steadily looks like a still object through
        the wrist sensor, and what is left of the push as the robot backs away is evidence for
        the learned reading. The port backs off and holds again (``FramePort.probe``); the
        sensors are read after it. ``hold``: :meth:`hold`'s reading, when already made."""
        probe = getattr(self.port, "probe", None)
        if probe is None:
            return None
        judged = (hold if hold is not None else self.hold(ex, direction))[0]
        if judged not in ("still", "moving"):
            return None
        out = probe(node)
        if out is not None:
            self._rec("contact-probe", node, back_m=out.get("back_m"), samples=int(len(out["trace"])))
        return out
