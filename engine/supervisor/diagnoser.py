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

The evidence of the hold after a stop (the ``contact-motion`` reading, was the
object moving?) comes from the execution monitor's trace readers
(:func:`engine.supervisor.monitor.object_motion`, :func:`~engine.supervisor.monitor.probed_motion`).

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

from engine.causal import CausalGraph
from engine.supervisor.abstention import abstain, confidence
from engine.supervisor.explanation import CausalExplainer, fact_reason
from engine.supervisor.contact import (TYPED_OPERATIONS, end_press, push_cos, push_reason, push_type,
                                      end_push)
from engine.supervisor.monitor import Symptom, hold_evidence

__all__ = ["Diagnosis", "Diagnoser", "SIGNAL_SENSORS", "end_push"]  # end_push: from engine.supervisor.contact

log = logging.getLogger(__name__)

#: Signal-health readings: anything but "ok" means the trace cannot be trusted.
SIGNAL_SENSORS = {"ft-signal": "ok", "controller": "ok"}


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

    def journal_record(self) -> dict:
        """What the journal's ``diagnosis`` event holds of it."""
        return {"failure": self.failure, "family": self.family, "level": self.level, "source": self.source,
                "summary": self.summary, "levels": self.levels, "causes": self.causes,
                "attributes": self.attributes, "support": self.support, "set_aside": self.set_aside,
                "also": self.also, "reason": self.reason, "confirmed": self.confirmed,
                "contact": self.contact}

    def to_dict(self) -> dict:
        return {"episode": self.episode, "node": self.node, "operation": self.operation,
                "confirmed": self.confirmed, "attributes": dict(self.attributes),
                "failure": self.failure, "also": list(self.also), "family": self.family,
                "level": self.level, "levels": list(self.levels), "taxonomy_path": list(self._path),
                "source": self.source, "support": self.support, "summary": self.summary,
                "causes": list(self.causes), "set_aside": self.set_aside,
                "needs_operator": self.needs_operator, "reason": self.reason, "contact": dict(self.contact),
                "classifications": [dict(c) for c in self.classifications]}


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
        self.kb = kb
        self.engine = engine
        self.graph = graph if graph is not None else CausalGraph.from_kb(kb)
        self.explainer = CausalExplainer(kb, self.graph, max_causes=max_causes)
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
        """Ranked causal chains for ``failure`` given sensor ``evidence``
        (:meth:`CausalExplainer.explain`)."""
        return self.explainer.explain(failure, evidence)

    #: How far a learned conclusion can be trusted (:func:`engine.supervisor.abstention.confidence`).
    confidence = staticmethod(confidence)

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
        d = Diagnosis(episode=episode, node=symptom.node.id, operation=symptom.operation)
        sensors = self._hold_evidence(d, symptom)
        if self._sensor_noise(d, symptom):
            return d
        cls, diags = self._run_rules(d, episode, symptom)
        abstained, diags = self._weigh_values(d, cls, diags, episode)
        diags = self.explainer.rule_out(d, diags, sensors, self.engine, episode)
        source_of = {}
        for f in diags:
            source_of.setdefault(str(f.get("failure")), str(f.get("source")))
        deepest = self._deepest(diags)
        if not self._classify(d, deepest, source_of, diags, sensors, symptom, episode):
            return d
        if symptom.kind == "deviation" and sensors.get("contact-motion") in ("still", "moving") \
                and d.confirmed and symptom.operation in TYPED_OPERATIONS:
            self._type_from_hold(d, symptom, episode)
        if abstained:
            # the hold may settle the failure type, not the levels below it that were withdrawn:
            # the operator is still asked from there down
            d.needs_operator = True
            d.reason = abstained
        if d.failure and not self._generic(d.failure):
            self.explainer.explain_diagnosis(d, deepest, source_of, diags, sensors)
        return d

    # -- the steps of a diagnosis
    def _hold_evidence(self, d: Diagnosis, symptom: Symptom) -> dict[str, str]:
        """The symptom's sensors with what the hold after the stop (and the probe) give."""
        sensors, d.contact = hold_evidence(symptom)
        return sensors

    def _sensor_noise(self, d: Diagnosis, symptom: Symptom) -> bool:
        """Failure confirmation (paper II-3): a sample just past the band edge, by less than
        the band's own spread, is the sensor's noise, not a failure (``d`` says so)."""
        if not (symptom.kind == "deviation" and symptom.excess_sigma is not None
                and symptom.excess_sigma < self.confirm_sigma):
            return False
        d.confirmed = False
        d.source = "monitor"
        d.levels = ["deviation detected",
                    f"not confirmed: {symptom.excess_sigma:.2f} std outside the band (sensor noise)"]
        d.reason = f"breach of {symptom.excess_sigma:.2f} std < {self.confirm_sigma:g} std"
        return True

    def _run_rules(self, d: Diagnosis, episode: str, symptom: Symptom) -> tuple[list[dict], list[dict]]:
        """Assert the deviation, the cell's own fault report and the window's features; run the
        learned and hand rules; the episode's ``classification`` and ``diagnosis`` facts."""
        tax = self.kb.taxonomy
        eng = self.engine
        eng.clear_firings()
        facts: list[tuple[str, dict]] = []
        if symptom.kind == "deviation":
            b = symptom.breach or {}
            facts.append(("deviation", {"episode": episode, "node": symptom.node.id,
                                        "operation": symptom.operation or "none", "kind": "sensory",
                                        "channel": str(b.get("channel")), "sample": int(b.get("sample") or 0),
                                        "amount": float(b.get("amount") or 0.0)}))
            if "push_kept" in d.contact:   # read by 40-recovery.clp: did the part slide in the fingers?
                facts.append(("feature", {"episode": episode, "name": "hold-push-kept", "value": d.contact["push_kept"]}))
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
            read = eng.slot_values("feature", "name")   # a feature no rule reads is left out
            facts.extend(("feature", {"episode": episode, "name": n, "value": float(v)})
                         for n, v in d.features.items() if read is None or n in read)
        if facts:
            eng.assert_facts(facts)
        eng.run()
        d.firings = list(symptom.firings) + list(eng.firings)
        cls = [f for f in eng.facts("classification") if str(f.get("episode")) == episode]
        diags = [f for f in eng.facts("diagnosis") if str(f.get("episode")) == episode]
        d.classifications = [{k: v for k, v in f.items() if not k.startswith("__")} for f in cls]
        return cls, diags

    def _weigh_values(self, d: Diagnosis, cls: list[dict], diags: list[dict], episode: str
                      ) -> tuple[str, list[dict]]:
        """The attribute values: per attribute the best-supported conclusion, those not confident
        enough dropped (:meth:`_abstain`), the diagnoses the others contradict withdrawn.
        Returns the abstention's reason and the diagnosis facts that remain."""
        tax = self.kb.taxonomy
        eng = self.engine
        best: dict[str, dict] = {}
        for f in cls:
            a = str(f.get("attribute"))
            if a not in best or float(f.get("support") or 0) > float(best[a].get("support") or 0):
                best[a] = f
        d.attributes = {a: str(f.get("value")) for a, f in best.items()}
        abstained, cls, diags = abstain(self.kb, d, best, cls, diags, eng, episode,
                                        min_confidence=self.min_confidence, min_support=self.min_support)
        supports = [float(f.get("support") or 0) for f in best.values()]
        d.support = min(supports) if supports else None
        if not d.attributes:
            return abstained, diags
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
        return abstained, diags

    def _deepest(self, diags: list[dict]) -> list[str]:
        """The diagnosed taxonomy nodes no other diagnosed node refines."""
        tax = self.kb.taxonomy
        names = {str(f["failure"]) for f in diags if str(f.get("failure")) in tax}
        return [n for n in names if not any(o != n and tax.is_a(o, n) for o in names)]

    def _classify(self, d: Diagnosis, deepest: list[str], source_of: dict[str, str], diags: list[dict],
                  sensors: Mapping[str, str], symptom: Symptom, episode: str) -> bool:
        """Choose the diagnosis among the deepest nodes: a system fault first, then the most
        specific execution failure; a normal window with a contact held is a collision; a
        normal window alone is not confirmed (returns False: the diagnosis ends there)."""
        tax = self.kb.taxonomy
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
            d.reason = fact_reason(diags, primary) or "system fault"
        elif specific:
            self._classify_specific(d, specific, source_of, diags, symptom)
        elif d.attributes.get("behavior") == "normal" and sensors.get("contact-motion") in ("still", "moving"):
            # The window looks normal to the learned rules, but something still presses on the
            # robot while the arm is held still: a collision, of the kind the rules cannot say.
            self._set(d, "collision", [], "hand", None, symptom)
            d.reason = (f"the learned rules see a normal window, but a contact of {d.contact.get('force')} N "
                        f"stays while the arm is held still")
            self.engine.assert_fact("diagnosis", episode=episode, failure="collision",
                                    level=int(tax["collision"].level), source="hand", reason=d.reason[:200])
            self.engine.run()
            d.firings = d.firings + list(self.engine.firings)
        elif d.attributes.get("behavior") == "normal":
            d.confirmed = False
            d.source = "learned"
            d.levels = ["deviation detected", "not confirmed: the learned rules classify the trace as normal"]
            d.reason = "the learned rules classify the trace as normal behaviour"
            return False
        else:
            generic = sorted(deepest, key=lambda n: -tax[n].level)
            if generic:
                self._set(d, generic[0], [], source_of.get(generic[0], "hand"), d.support, symptom)
            else:
                d.levels = ["deviation detected"]
            d.needs_operator = True
            d.reason = ("the rules could not classify this failure" if not d.attributes else
                        f"attributes {d.attributes} identify no taxonomy node")
        return True

    def _classify_specific(self, d: Diagnosis, specific: list[str], source_of: dict[str, str],
                           diags: list[dict], symptom: Symptom) -> None:
        tax = self.kb.taxonomy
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
        d.reason = fact_reason(diags, primary) or ""
        if src == "learned" and d.support is not None and d.support < self.min_support:
            d.needs_operator = True
            d.reason = f"classification support {d.support:g} below {self.min_support:g}"

    def _type_from_hold(self, d: Diagnosis, symptom: Symptom, episode: str) -> None:
        """Obstruction, front collision or collision, from the push the F/T sensor measured.

        The labels call a failure an obstruction when the robot, holding its last
        increment, still presses on something with more than 100 N in each of the last
        four samples (the pushes on all the faces it touches added up), else a front
        collision when the contact pushed within 50 degrees of the motion, against it
        (``cell.sim.labels``). The F/T sensor measures that push (over its reading before
        the move): how hard at the end of the hold, along plus across the tool's axis
        (:func:`~engine.supervisor.contact.end_press`: the vector sum understates an object
        pressing on two faces; a push near the bound still growing is one that pushes cancel
        on, :func:`~engine.supervisor.contact.blocked`), and along which axis it pushed,
        summed over the whole contact (:func:`~engine.supervisor.contact.push_cos`,
        ``push_cos``; the labels weigh every contact normal of the episode by its force).
        A learned type that contradicts them gives way (on the tuning campaigns, seeds 11000,
        13000 and 17000, the summed push read front or not right in 116 of 119 collisions,
        the axis of the peak alone in 107).
        """
        tax = self.kb.taxonomy
        push, press = end_push(symptom.trace), end_press(symptom.trace)
        if push is None or press is None:
            return
        d.contact["end_force"] = round(push, 2)
        d.contact["end_press"] = round(press, 2)
        learned = d.attributes.get("failure_type")
        axis = push_cos(symptom.trace, symptom.direction)
        if axis is not None:
            d.contact["push_cos"] = round(axis, 3)
        kind = push_type(press, axis, d.contact, symptom.operation, learned)
        if kind is None or learned == kind:
            return
        d.attributes["failure_type"] = kind
        node = {"fr_collision": "front-collision"}.get(kind, kind)
        chain = tax.path(d.failure) if d.failure in tax else []
        if node in chain and not (kind == "collision" and "front-collision" in chain):
            return
        reason = push_reason(kind, press, axis, d.contact, symptom.operation)
        consequence = d.failure if d.failure in tax and any(
            x in tax.path(d.failure) for x in ("part-moved", "part-lost")) else None
        also = [a for a in ([consequence] if consequence else []) + list(d.also)
                if a in tax and "collision" not in tax.path(a) and "obstruction" not in tax.path(a)]
        self._set(d, node, also, "hand", d.support, symptom)
        d.reason = (d.reason + "; " if d.reason else "") + reason
        d.needs_operator = False
        self.engine.assert_fact("diagnosis", episode=episode, failure=node, level=int(tax[node].level),
                                source="hand", reason=reason[:200])
        self.engine.run()
        d.firings = d.firings + list(self.engine.firings)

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


