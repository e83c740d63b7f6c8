"""Failure diagnosis (paper §II-3, Fig. 3): confirm, classify at every level the evidence supports, explain.

Given a :class:`Symptom` (what monitoring saw: a band breach, a controller
fault, a precondition or an intended effect not met), the :class:`Diagnoser`

1. confirms it: the signal-health readings (``ft-signal``, ``controller``)
   and the discrete sensors are read again;
2. turns the trace window (GET_BEHAVIOR) into features (``learning.features``)
   and asserts them as ``feature`` facts with the ``sensor``, ``world`` and
   ``deviation`` facts, then runs the learned rules of ``kb/learned`` together
   with the hand-written diagnosis rules;
3. reads back the ``classification`` facts (attribute values with their rule
   and support) and the hand rules' ``diagnosis`` facts, maps the attribute
   values to the deepest taxonomy nodes they identify, and gives the
   diagnosis at every level reached: "deviation detected" < "approach-ungrasp
   failure" < "collision" < "front collision, part moved";
4. explains it with the causal graph against the evidence (sensors).

**Was the object moving?** The force/torque trace of the interrupted move
alone does not tell a moving object from a still one. After a stop the robot
holds its last increment while the monitor keeps recording, as the paper's
cell could: :func:`object_motion` judges the object from that hold. A still
object is met head-on by the face leading the motion and, the arm held still,
presses back with a steady force; a moving object comes from the side, or
keeps pushing (the force grows) or passes (it falls) while the arm stands
still; a head-on push that falls away over the hold is an object the robot
pushed aside, which stood still. The judgement is the ``contact-motion`` reading (``still``,
``moving``, ``none`` without a contact), evidence for the causal links of
``kb/causal.yaml`` and a ``sensor`` fact for the rules.

A system fault (a controller that does not answer, a force sensor that drops
out) is never reported as a collision: when the monitor or a hand rule says
the signal or the controller is bad, that diagnosis wins and the learned
classification of the (untrustworthy) force trace is set aside, with the
reason recorded.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from engine.causal import CausalGraph, explain
from engine.plans import PlanNode

__all__ = ["Symptom", "Diagnosis", "Diagnoser", "chain_to_dict", "SIGNAL_SENSORS", "object_motion",
           "motion_direction", "breach_excess", "probed_motion"]

log = logging.getLogger(__name__)

#: Signal-health readings: anything but "ok" means the trace cannot be trusted.
SIGNAL_SENSORS = {"ft-signal": "ok", "controller": "ok"}


#: The hold after a stop: the increments already sent still run for this many samples.
HOLD_START = 4
CONTACT_N = 15.0        # a contact force below this (over the rest reading) is no contact
LATERAL_COS = 0.3       # a contact force this far off the motion's axis comes from the side
CHANGE = 0.1            # the force changing this much (std / mean) while the arm is held still
GAVE_WAY = -0.5         # a head-on push falling by half over the hold: the object was pushed aside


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
    """
    if trace is None or sample is None:
        return None, {}
    tr = np.asarray(trace, dtype=float)
    if tr.ndim != 2 or tr.shape[1] < 3 or not np.all(np.isfinite(tr[:, :3])):
        return None, {}
    hold = tr[int(sample) + HOLD_START:, :3]
    if len(hold) < 4:
        return None, {}
    rest = tr[:2, :3].mean(axis=0)     # before the move gets going: no motion, no contact
    push = hold - rest
    mag = np.linalg.norm(push, axis=1)
    first = float(mag[:3].mean())
    if first < CONTACT_N and float(mag.max()) < CONTACT_N:
        return "none", {"force": round(first, 2)}
    med = float(np.median(mag))
    kept = mag[mag >= 0.2 * med] if med > CONTACT_N else mag   # a contact flickering off for one sample
    change = float(np.std(kept) / max(float(kept.mean()), 1e-9))
    trend = float((kept[-3:].mean() - kept[:3].mean()) / max(float(kept[:3].mean()), 1e-9))
    info = {"force": round(first, 2), "change": round(change, 3), "trend": round(trend, 3)}
    lateral = False
    if direction is not None and np.linalg.norm(direction) > 1e-9:
        mean = push[:3].mean(axis=0)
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
    verdict = "moving" if first > PROBE_CONTACT_N and kept >= PROBE_KEPT else judged
    info["probe"] = verdict
    return verdict, info


OBSTRUCTION_N = 100.0   # the labels' obstruction: still pressing this hard at the end (cell.sim.labels)
#: Operations whose failures have a failure type (collision, front collision, obstruction).
TYPED_OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")


def end_push(trace: np.ndarray | None, last: int = 4) -> float | None:
    """The least force over the rest reading in the ``last`` samples of a trace (N)."""
    if trace is None:
        return None
    tr = np.asarray(trace, dtype=float)
    if tr.ndim != 2 or len(tr) < last + 2 or not np.all(np.isfinite(tr[:, :3])):
        return None
    return float(np.linalg.norm(tr[-last:, :3] - tr[:2, :3].mean(axis=0), axis=1).min())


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
    from engine.supervisor.cellport import MOTIONS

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
    probe: dict | None = None             # the active probe after the stop (FramePort._probe)
    firings: list[Any] = field(default_factory=list)  # of the check that found it


@dataclass
class Diagnosis:
    """The diagnosis of one failure episode, at the depth the evidence supports."""

    episode: str
    node: str
    operation: str | None
    confirmed: bool = True
    attributes: dict[str, str] = field(default_factory=dict)
    classifications: list[dict] = field(default_factory=list)
    failure: str | None = None            # deepest taxonomy node reached
    also: list[str] = field(default_factory=list)   # other deepest nodes that hold (part-moved ...)
    family: str | None = None
    level: int = 0                        # detail level reached (0 = "deviation detected")
    levels: list[str] = field(default_factory=list)
    source: str = "none"                  # learned | hand | monitor | operator | none
    support: float | None = None
    causes: list[dict] = field(default_factory=list)
    firings: list[Any] = field(default_factory=list)
    set_aside: str = ""                   # why a learned classification was not used
    needs_operator: bool = False
    reason: str = ""
    features: dict[str, float] = field(default_factory=dict)
    contact: dict = field(default_factory=dict)   # the hold after the stop (object_motion's details)

    @property
    def summary(self) -> str:
        return self.levels[-1] if self.levels else "deviation detected"

    @property
    def path(self) -> list[str]:
        return list(self._path)

    _path: list[str] = field(default_factory=list, repr=False)

    def to_dict(self) -> dict:
        return {"episode": self.episode, "node": self.node, "operation": self.operation,
                "confirmed": self.confirmed, "attributes": dict(self.attributes),
                "failure": self.failure, "also": list(self.also), "family": self.family,
                "level": self.level, "levels": list(self.levels), "taxonomy_path": list(self._path),
                "source": self.source, "support": self.support, "summary": self.summary,
                "causes": list(self.causes), "set_aside": self.set_aside,
                "needs_operator": self.needs_operator, "reason": self.reason, "contact": dict(self.contact),
                "classifications": [dict(c) for c in self.classifications]}


def _copied(value: Any) -> Any:
    """A copy of plain data (dicts, lists, tuples of atoms): what ``copy.deepcopy``
    gives for it, at a third of the cost."""
    if isinstance(value, dict):
        return {k: _copied(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copied(v) for v in value]
    if isinstance(value, tuple):
        return tuple(_copied(v) for v in value)
    return value


def chain_to_dict(chain: Any) -> dict:
    """An ``engine.causal.Chain`` as plain data for the journal and JSON."""
    links = []
    for lj in getattr(chain, "links", []) or []:
        links.append({"cause": getattr(lj, "cause", None), "effect": getattr(lj, "effect", None),
                      "status": getattr(lj, "status", None),
                      "evidence": [str(e) for e in (getattr(lj, "evidence", None) or [])]})
    return {"nodes": list(getattr(chain, "nodes", [])), "score": float(getattr(chain, "score", 0.0)),
            "links": links}


class Diagnoser:
    """Classify and explain failures with the engine's rules and the causal graph.

    ``min_support``: a learned classification whose rules cover fewer training
    examples than this is not trusted alone (the operator is asked).
    """

    def __init__(self, kb: Any, engine: Any, *, feature_extractor: Any = None, graph: Any = None,
                 min_support: float = 3.0, max_causes: int = 5, confirm_sigma: float = 2.0,
                 min_confidence: float = 0.5) -> None:
        self.min_confidence = float(min_confidence)
        self.confirm_sigma = float(confirm_sigma)
        self._explained: dict[tuple, list[dict]] = {}
        self.kb = kb
        self.engine = engine
        self.graph = graph if graph is not None else CausalGraph.from_kb(kb)
        self.min_support = float(min_support)
        self.max_causes = max_causes
        self._fx = feature_extractor
        if feature_extractor is None:
            import learning.features  # noqa: F401 - imported now, not at the first failure

    # -- helpers
    def _extractor(self, operation: str | None):
        if self._fx is not None:
            return self._fx
        from learning.features import FeatureExtractor

        spec = self.kb.domain_for(operation) if operation else None
        fs = getattr(spec, "features", None)
        if fs is not None:
            return FeatureExtractor(n_windows=fs.n_windows, slopes=fs.slopes, monotonicity=fs.monotonicity)
        return FeatureExtractor()

    def _levels(self, symptom: Any, path: list[str], also: list[str]) -> list[str]:
        """Readable diagnoses from the least to the most detailed: how it was detected
        ("deviation detected" < "approach-ungrasp failure", or "discrete check failed" <
        "intended effect not achieved"), then what it is, then what else holds."""
        tax = self.kb.taxonomy
        operation = symptom.operation if symptom is not None else None
        kind = symptom.kind if symptom is not None else "deviation"
        title = lambda n: tax[n].title if n in tax else n.replace("-", " ")  # noqa: E731
        if kind in ("deviation", "fault"):
            levels = ["deviation detected"]
            if path and path[0] == "execution-failure":
                levels.append(title(f"{operation}-failure") if operation else "execution failure")
        else:
            levels = [title("discrete-check-failed"),
                      title("precondition-not-met" if kind == "precondition" else "intended-effect-not-achieved")]
        skip = set(self.DETECTION_NODES) | {f"{operation}-failure", "execution-failure"}
        for name in path:
            if name not in skip and title(name) not in levels:
                levels.append(title(name))
        extra = [title(a) for a in also if a not in skip]
        if extra:
            levels[-1] = levels[-1] + ", " + ", ".join(extra)
        return levels

    def explain(self, failure: str, evidence: Mapping[str, str]) -> list[dict]:
        """Ranked causal chains for ``failure`` given sensor ``evidence``.

        The graph does not change while the supervisor runs, so an answer is kept
        for the next failure with the same evidence (copies are handed out).
        """
        key = (failure, tuple(sorted((str(k), str(v)) for k, v in evidence.items())))
        if key not in self._explained:
            try:
                ex = explain(self.graph, failure, dict(evidence))
            except Exception as exc:  # an explanation failing must not hide the diagnosis
                log.warning("causal explanation of %s failed: %s", failure, exc)
                return []
            self._explained[key] = [chain_to_dict(c) for c in list(getattr(ex, "chains", []))[: self.max_causes]]
        return _copied(self._explained[key])

    # -- the diagnosis
    #: Nodes that say how a failure was detected, not what it is.
    DETECTION_NODES = ("deviation-detected", "discrete-check-failed", "precondition-not-met",
                       "intended-effect-not-achieved")

    def _generic(self, name: str) -> bool:
        """A node that says only that something deviated (no classification behind it)."""
        tax = self.kb.taxonomy
        node = tax[name]
        if node.parent is None or name == "deviation-detected":
            return True
        return node.parent == "deviation-detected" and not (node.attributes or node.attribute_sets) \
            and name.endswith("-failure")

    def diagnose(self, episode: str, symptom: Symptom) -> Diagnosis:
        """Diagnose one failure (``episode`` is its name in the engine's facts).

        The engine's firings for it (with those of the discrete check that
        found it, if any) are in ``Diagnosis.firings``.
        """
        tax = self.kb.taxonomy
        d = Diagnosis(episode=episode, node=symptom.node.id, operation=symptom.operation)
        sensors = dict(symptom.sensors)
        eng = self.engine
        if symptom.kind == "deviation" and symptom.trace is not None:
            judged, d.contact = object_motion(symptom.trace, (symptom.breach or {}).get("sample"),
                                              symptom.direction)
            if symptom.probe is not None and judged in ("still", "moving"):
                judged, d.contact = probed_motion(symptom.trace, symptom.probe, judged, d.contact)
            if judged is not None:
                sensors["contact-motion"] = judged
        if symptom.kind == "deviation" and symptom.excess_sigma is not None \
                and symptom.excess_sigma < self.confirm_sigma:
            # Failure confirmation (paper II-3): a sample just past the band edge, by less
            # than the band's own spread, is the sensor's noise, not a failure.
            d.confirmed = False
            d.source = "monitor"
            d.levels = ["deviation detected",
                        f"not confirmed: {symptom.excess_sigma:.2f} std outside the band (sensor noise)"]
            d.reason = f"breach of {symptom.excess_sigma:.2f} std < {self.confirm_sigma:g} std"
            return d
        eng.clear_firings()
        facts: list[tuple[str, dict]] = []
        if symptom.kind == "deviation":
            b = symptom.breach or {}
            facts.append(("deviation", {"episode": episode, "node": symptom.node.id,
                                        "operation": symptom.operation or "none", "kind": "sensory",
                                        "channel": str(b.get("channel")), "sample": int(b.get("sample") or 0),
                                        "amount": float(b.get("amount") or 0.0)}))
        elif symptom.kind == "fault":
            fault = symptom.fault or ""
            channel = ("ft-signal" if fault.startswith("ft-") else
                       "controller" if fault.startswith(("controller", "connection")) else "discrete-sensor")
            facts.append(("deviation", {"episode": episode, "node": symptom.node.id,
                                        "operation": symptom.operation or "none", "kind": "signal",
                                        "channel": channel, "literal": [str(symptom.fault)]}))
            if symptom.fault in tax:
                # The cell itself said what failed (a typed controller fault).
                facts.append(("diagnosis", {"episode": episode, "failure": symptom.fault,
                                            "level": int(tax[symptom.fault].level), "source": "hand",
                                            "reason": f"the cell reported: {symptom.message}"[:200]}))
        window = symptom.window
        if window is not None and symptom.kind == "deviation" and np.all(np.isfinite(window)):
            fx = self._extractor(symptom.operation)
            X = fx.transform(np.asarray(window, dtype=float)[None, :, :])[0]
            d.features = {n: float(v) for n, v in zip(fx.names_, X)}
            facts.extend(("feature", {"episode": episode, "name": n, "value": float(v)})
                         for n, v in d.features.items())
        if facts:
            eng.assert_facts(facts)
        eng.run()
        d.firings = list(symptom.firings) + list(eng.firings)
        cls = [f for f in eng.facts("classification") if str(f.get("episode")) == episode]
        diags = [f for f in eng.facts("diagnosis") if str(f.get("episode")) == episode]
        d.classifications = [{k: v for k, v in f.items() if not k.startswith("__")} for f in cls]

        # Attribute values: per attribute, the conclusion with the most support.
        best: dict[str, dict] = {}
        for f in cls:
            a = str(f.get("attribute"))
            if a not in best or float(f.get("support") or 0) > float(best[a].get("support") or 0):
                best[a] = f
        d.attributes = {a: str(f.get("value")) for a, f in best.items()}
        abstained, cls, diags = self._abstain(d, best, cls, diags, eng, episode)
        supports = [float(f.get("support") or 0) for f in best.values()]
        d.support = min(supports) if supports else None

        if d.attributes:
            # Several learned rules may conclude one attribute differently (a leaf and a
            # concept node of the hierarchy); the mapping rules have mapped every value.
            # Keep the diagnoses the best-supported values identify, withdraw the others,
            # and the recovery proposals made from them (recovery re-runs on what stays).
            keep = set()
            for hit in tax.match(d.attributes):
                keep.update(tax.path(hit))
            drop = [f for f in diags if f.get("source") == "learned" and str(f.get("failure")) not in keep]
            if drop:
                props = [f for f in eng.facts("recovery-proposal") if str(f.get("episode")) == episode]
                # the outvoted conclusions go too, or the mapping rules would map them again
                losers = [f for f in cls if f is not best.get(str(f.get("attribute")))]
                eng.retract([f["__index"] for f in drop + props + losers])
                diags = [f for f in diags if f not in drop]
                d.set_aside = "withdrawn (contradicted by better-supported values): " + ", ".join(
                    sorted({str(f["failure"]) for f in drop}))
        # Against the evidence: a learned conclusion every cause of which the discrete
        # sensors rule out (part lost while the gripper is clamping a part) is withdrawn.
        ruled_out = sorted({str(f["failure"]) for f in diags if f.get("source") == "learned"
                            and self._ruled_out(str(f["failure"]), sensors)})
        if ruled_out:
            gone = [f for f in diags if f.get("source") == "learned" and
                    any(tax.is_a(str(f["failure"]), r) for r in ruled_out if str(f["failure"]) in tax)]
            props = [f for f in eng.facts("recovery-proposal") if str(f.get("episode")) == episode]
            values = {(a, v) for r in ruled_out for s_ in (tax[r].attribute_sets or ()) for a, v in s_.items()}
            concl = [f for f in eng.facts("classification") if str(f.get("episode")) == episode
                     and (str(f.get("attribute")), str(f.get("value"))) in values]
            eng.retract([f["__index"] for f in gone + props + concl])
            diags = [f for f in diags if f not in gone]
            d.attributes = {a: v for a, v in d.attributes.items() if (a, v) not in values}
            why = ", ".join(f"{r} (every cause excluded by " + ", ".join(sorted(self._excluders(r, sensors))) + ")"
                            for r in ruled_out)
            d.set_aside = (d.set_aside + "; " if d.set_aside else "") + "ruled out by the sensors: " + why
        names = {str(f["failure"]) for f in diags if str(f.get("failure")) in tax}
        source_of = {}
        for f in diags:
            source_of.setdefault(str(f.get("failure")), str(f.get("source")))
        deepest = [n for n in names if not any(o != n and tax.is_a(o, n) for o in names)]
        specific = [n for n in deepest if not self._generic(n)]
        system = [n for n in specific if tax[n].family == "system-fault"]
        if d.attributes and (system or symptom.kind == "fault"):
            d.set_aside = (f"learned classification {d.attributes} set aside: the force signal or the "
                           "controller is not trustworthy")
        if system:
            # What the force trace seemed to say is not evidence once the signal or the
            # device is known to be faulty: it stays in set_aside, not in the attributes.
            d.attributes = {}
            primary = sorted(system, key=lambda n: (-tax[n].level, n))[0]
            self._set(d, primary, [], source_of.get(primary, "hand"), None, symptom)
            d.reason = self._reason(diags, primary) or "system fault"
        elif specific:
            order = {"hand": 0, "operator": 1, "learned": 2}
            # Execution failures first (what happened), then the other families (why); a node
            # that only says how the failure was noticed (precondition not met) comes after a
            # diagnosed cause (the wrong tool attached, the jig missing).
            ranked = sorted(specific, key=lambda n: (n in self.DETECTION_NODES,
                                                     tax[n].family != "execution-failure", -tax[n].level,
                                                     order.get(source_of.get(n, ""), 3), n))
            primary = ranked[0]
            also = [n for n in ranked[1:] if tax[n].family == "execution-failure"]
            src = source_of.get(primary, "hand")
            self._set(d, primary, also, src, d.support if src == "learned" else None, symptom)
            d.reason = self._reason(diags, primary) or ""
            if src == "learned" and d.support is not None and d.support < self.min_support:
                d.needs_operator = True
                d.reason = f"classification support {d.support:g} below {self.min_support:g}"
        elif d.attributes.get("behavior") == "normal" and sensors.get("contact-motion") in ("still", "moving"):
            # The window looks normal to the learned rules, but something still presses on the
            # robot while the arm is held still: a collision, of the kind the rules cannot say.
            self._set(d, "collision", [], "hand", None, symptom)
            d.reason = (f"the learned rules see a normal window, but a contact of {d.contact.get('force')} N "
                        f"stays while the arm is held still")
            eng.assert_fact("diagnosis", episode=episode, failure="collision", level=int(tax["collision"].level),
                            source="hand", reason=d.reason[:200])
            eng.run()
            d.firings = d.firings + list(eng.firings)
        elif d.attributes.get("behavior") == "normal":
            d.confirmed = False
            d.source = "learned"
            d.levels = ["deviation detected", "not confirmed: the learned rules classify the trace as normal"]
            d.reason = "the learned rules classify the trace as normal behaviour"
            return d
        else:
            generic = sorted(deepest, key=lambda n: -tax[n].level)
            self._set(d, generic[0], [], source_of.get(generic[0], "hand"), d.support, symptom) if generic \
                else None
            if not generic:
                d.levels = ["deviation detected"]
            d.needs_operator = True
            d.reason = ("the rules could not classify this failure" if not d.attributes else
                        f"attributes {d.attributes} identify no taxonomy node")
        if symptom.kind == "deviation" and sensors.get("contact-motion") in ("still", "moving") \
                and d.confirmed and symptom.operation in TYPED_OPERATIONS:
            self._type_from_hold(d, symptom, episode)
        if abstained:
            # the hold may settle the failure type, not the levels below it that were withdrawn:
            # the operator is still asked from there down
            d.needs_operator = True
            d.reason = abstained
        if d.failure and not self._generic(d.failure):
            d.causes = self.explain(d.failure, sensors)
            if sensors.get("contact-motion") in ("still", "moving") and d.also:
                # The robot touched something (the hold says so): a part lost or moved along
                # with a collision is explained through that collision too, and the chains of
                # both are ranked together.
                more = [c for a in d.also if a in tax and tax[a].family == "execution-failure"
                        for c in self.explain(a, sensors)]
                if more:
                    d.causes = sorted(d.causes + more, key=lambda c: -float(c.get("score") or 0.0))[
                        : self.max_causes]
            d.causes = self._refined(d.causes)
            # A cause the discrete sensors established (a hand rule diagnosed the wrong tool)
            # is no longer a hypothesis: its chains go first, or it is the cause outright.
            known = [n for n in deepest if n in tax and tax[n].family == "external-exception"
                     and source_of.get(n) == "hand" and n != d.failure]
            if known:
                first = [c for c in d.causes if c.get("nodes") and c["nodes"][0] in known]
                rest = [c for c in d.causes if c not in first]
                if not first:
                    first = [{"nodes": [known[0], d.failure], "score": 1.0,
                              "links": [{"cause": known[0], "effect": d.failure, "status": "diagnosed",
                                         "evidence": [self._reason(diags, known[0]) or "hand rule"]}]}]
                d.causes = first + rest
        return d

    # -- abstention: stop at the taxonomy level the evidence supports
    @staticmethod
    def confidence(fact: Mapping[str, Any]) -> float:
        """How far a learned conclusion can be trusted: the Laplace estimate of its rule's accuracy
        for that attribute, ``(support · (1 − error) + 1) / (support + 2)`` (an ensemble's tally
        gives as error 1 − the vote share of the value)."""
        n = max(float(fact.get("support") or 0), 0.0)
        err = min(max(float(fact.get("error") or 0.0), 0.0), 1.0)
        return (n * (1.0 - err) + 1.0) / (n + 2.0)

    def _level_order(self, operation: str | None, attributes) -> list[str]:
        """The attributes in the order of the operation's hierarchy: top level first, then what each
        value enables (attributes the domain does not order come last)."""
        spec = self.kb.domain_for(operation) if operation else None
        if spec is None:
            return sorted(attributes)
        order = list(spec.top_level)
        for a in order:
            for attr, _value, enabled in spec.enabling:
                if attr == a:
                    order += [e for e in enabled if e not in order]
        return [a for a in order if a in attributes] + sorted(a for a in attributes if a not in order)

    def _abstain(self, d: Diagnosis, best: dict[str, dict], cls: list[dict], diags: list[dict], eng: Any,
                 episode: str) -> tuple[str, list[dict], list[dict]]:
        """Drop the attribute values below ``min_confidence`` and every value below them in the
        hierarchy (their classification facts are retracted, so the diagnosis stops at the level
        above). Returns the reason for the operator ("" when all were confident enough) and the
        classification and diagnosis facts that remain."""
        if self.min_confidence <= 0 or not best:
            return "", cls, diags
        order = self._level_order(d.operation, best)
        enabled_by: dict[str, set[str]] = {}
        spec = self.kb.domain_for(d.operation) if d.operation else None
        for attr, _value, enabled in (spec.enabling if spec is not None else []):
            for e in enabled:
                enabled_by.setdefault(e, set()).add(attr)
        dropped: list[str] = []
        first = None
        top = best.get("behavior")
        if top is not None and str(top.get("value")) == "normal" and float(top.get("support") or 0) < self.min_support:
            # "normal" dismisses a deviation the monitor saw: not on the word of fewer than
            # min_support training examples
            dropped = list(order)
            first = ("behavior", self.confidence(top))
        for a in order if not dropped else ():
            c = self.confidence(best[a])
            if c < self.min_confidence or enabled_by.get(a, set()) & set(dropped):
                dropped.append(a)
                if first is None:
                    first = (a, c)
        if not dropped:
            return "", cls, diags
        gone = [f for f in cls if str(f.get("attribute")) in dropped]
        for a in dropped:
            best.pop(a, None)
            d.attributes.pop(a, None)
        if not d.attributes:
            # nothing learned is left: the learned diagnoses and what recovery proposed from them go too
            learned = [f for f in diags if f.get("source") == "learned"]
            props = [f for f in eng.facts("recovery-proposal") if str(f.get("episode")) == episode] \
                if learned else []
            gone += learned + props
            diags = [f for f in diags if f not in learned]
        eng.retract([f["__index"] for f in gone if "__index" in f])
        a, c = first
        tax = self.kb.taxonomy
        on_taxonomy = {k for node in tax for s_ in (node.attribute_sets or ()) for k in s_}
        if not set(dropped) & on_taxonomy:
            # only descriptive values (object size, weight ...) were unsure: the diagnosis keeps its level
            note = f"not confident enough, withdrawn: {', '.join(dropped)} (confidence of {a} {c:.2f})"
            d.set_aside = (d.set_aside + "; " if d.set_aside else "") + note
            return "", [f for f in cls if str(f.get("attribute")) not in dropped], diags
        if a == "behavior" and str(top.get("value")) == "normal" and c >= self.min_confidence:
            reason = (f"the learned rules call the trace normal on {float(top.get('support') or 0):g} training "
                      f"examples, fewer than {self.min_support:g}: not enough to dismiss the deviation")
        else:
            reason = (f"not confident enough from {a} down (confidence {c:.2f} below {self.min_confidence:g}): "
                      f"the learned rules stop at the level above")
        return reason, [f for f in cls if str(f.get("attribute")) not in dropped], diags

    def _type_from_hold(self, d: Diagnosis, symptom: Symptom, episode: str) -> None:
        """Obstruction or collision, from how hard the robot still presses at the end of the hold.

        The labels call a failure an obstruction when the robot, holding its last
        increment, still presses on something with more than 100 N in each of the last
        four samples (``cell.sim.labels``); the F/T sensor measures that push (over its
        reading before the move). A learned type that contradicts it gives way.
        """
        tax = self.kb.taxonomy
        push = end_push(symptom.trace)
        if push is None:
            return
        d.contact["end_force"] = round(push, 2)
        learned = d.attributes.get("failure_type")
        if push > OBSTRUCTION_N:
            kind = "obstruction"
        elif learned in ("collision", "fr_collision"):
            return
        else:
            kind = "collision"
        if learned == kind:
            return
        d.attributes["failure_type"] = kind
        chain = tax.path(d.failure) if d.failure in tax else []
        if kind in chain or (kind == "collision" and "collision" in chain):
            return
        reason = (f"the robot still presses with {push:.0f} N at the end of the hold" if kind == "obstruction"
                  else f"the push falls to {push:.0f} N by the end of the hold: nothing blocks the motion")
        consequence = d.failure if d.failure in tax and any(
            x in tax.path(d.failure) for x in ("part-moved", "part-lost")) else None
        also = [a for a in ([consequence] if consequence else []) + list(d.also)
                if a in tax and "collision" not in tax.path(a) and "obstruction" not in tax.path(a)]
        self._set(d, kind, also, "hand", d.support, symptom)
        d.reason = (d.reason + "; " if d.reason else "") + reason
        d.needs_operator = False
        self.engine.assert_fact("diagnosis", episode=episode, failure=kind, level=int(tax[kind].level),
                                source="hand", reason=reason[:200])
        self.engine.run()
        d.firings = d.firings + list(self.engine.firings)

    def _refined(self, causes: list[dict]) -> list[dict]:
        """A general root (unexpected object) ranked first goes behind a refinement of it whose
        link the evidence supports (unexpected moving object, by the hold after the stop):
        the evidence says which kind it was."""
        tax = self.kb.taxonomy
        if len(causes) < 2 or not causes[0].get("nodes"):
            return causes
        top = causes[0]["nodes"][0]
        for i, c in enumerate(causes[1:], start=1):
            root = (c.get("nodes") or [None])[0]
            first = (c.get("links") or [{}])[0]
            if root in tax and top in tax and root != top and top in tax.path(root) \
                    and first.get("status") == "supported":
                return [c] + causes[:i] + causes[i + 1:]
        return causes

    def _ruled_out(self, name: str, sensors: Mapping[str, str]) -> bool:
        links = [l for l in self.kb.causal if l.effect == name]
        return bool(links) and all(any(sensors.get(e.sensor) == e.value for e in l.excludes) for l in links)

    def _excluders(self, name: str, sensors: Mapping[str, str]) -> set[str]:
        return {str(e) for l in self.kb.causal if l.effect == name for e in l.excludes
                if sensors.get(e.sensor) == e.value}

    @staticmethod
    def _reason(diags: list[dict], name: str) -> str | None:
        for f in diags:
            if str(f.get("failure")) == name and f.get("reason"):
                return str(f["reason"])
        return None

    def apply_answer(self, d: Diagnosis, answer: Any, symptom: Symptom) -> None:
        """Take the operator's classification (a taxonomy path) into the diagnosis."""
        if not answer.classification:
            return
        sensors = symptom.sensors
        self._set(d, answer.failure, [], "operator", None, symptom)
        d.confirmed = True
        d.needs_operator = False
        d.attributes = dict(answer.attributes) or self.attributes_of(answer.failure, d.operation)
        d.reason = "classified by the operator"
        d.causes = self.explain(answer.failure, sensors)
        if answer.explanation:
            # The operator's cause goes first; the graph's chains stay as alternatives.
            mine = [c for c in d.causes if c["nodes"] and c["nodes"][0] == answer.explanation]
            rest = [c for c in d.causes if c not in mine]
            if not mine:
                mine = [{"nodes": [answer.explanation, answer.failure], "score": 1.0,
                         "links": [{"cause": answer.explanation, "effect": answer.failure,
                                    "status": "operator", "evidence": []}]}]
            d.causes = mine + rest

    def attributes_of(self, failure: str, operation: str | None) -> dict[str, str]:
        """Classification attribute values that a taxonomy node (and its ancestors) stand for."""
        tax = self.kb.taxonomy
        out: dict[str, str] = {}
        spec = self.kb.domain_for(operation) if operation else None
        for name in tax.path(failure):
            node = tax[name]
            sets = node.attribute_sets or ((node.attributes,) if node.attributes else ())
            chosen = None
            for s in sets:
                if spec is None or all(a in spec.attributes and v in spec.attributes[a] for a, v in s.items()):
                    chosen = s
                    break
            if chosen:
                out.update(chosen)
        if out and "behavior" not in out and spec is not None and "behavior" in spec.attributes:
            out["behavior"] = "failure"
        return out

    # -- internals
    def _set(self, d: Diagnosis, failure: str, also: list[str], source: str, support, symptom) -> None:
        tax = self.kb.taxonomy
        d.failure = failure
        d.also = [a for a in also if a != failure]
        d.family = tax[failure].family
        d._path = tax.path(failure)
        d.levels = self._levels(symptom, d._path, d.also)
        d.level = len(d.levels) - 1
        d.source = source
        d.support = support


