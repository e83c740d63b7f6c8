"""Explaining a diagnosis with the causal graph (paper §II-3, §III): ranked causal chains.

:class:`CausalExplainer` ranks the causal chains of the KB's causal graph
(:func:`engine.causal.explain`) that lead to a diagnosed failure, against the
evidence of the sensors (the ``contact-motion`` reading included), keeps each
answer for the next failure with the same evidence, puts a refinement the
evidence supports ahead of its general root, and a cause the hand rules
established ahead of the hypotheses. A learned conclusion every cause of which
the sensors exclude is withdrawn (:meth:`CausalExplainer.rule_out`).
"""
from __future__ import annotations

import logging
from typing import Any, Mapping

from engine.causal import explain

__all__ = ["CausalExplainer", "chain_to_dict", "fact_reason"]

log = logging.getLogger(__name__)

# the explainers' answers, per graph content and number of causes kept
_ANSWERS: dict[tuple, dict[tuple, list[dict]]] = {}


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


def fact_reason(diags: list[dict], name: str) -> str | None:
    """The reason slot of the first ``diagnosis`` fact naming ``name``."""
    for f in diags:
        if str(f.get("failure")) == name and f.get("reason"):
            return str(f["reason"])
    return None


class CausalExplainer:
    """Ranked causal chains for failures, from ``graph`` (a :class:`engine.causal.CausalGraph`).

    ``max_causes``: how many chains an explanation keeps.
    """

    def __init__(self, kb: Any, graph: Any, *, max_causes: int = 5) -> None:
        self.kb = kb
        self.graph = graph
        self.max_causes = max_causes
        # answers depend only on the graph's content and the failure's evidence:
        # kept for every explainer of a graph with the same content
        fingerprint = graph.fingerprint() if hasattr(graph, "fingerprint") else id(graph)
        if len(_ANSWERS) > 64:
            _ANSWERS.clear()
        self._explained: dict[tuple, list[dict]] = _ANSWERS.setdefault((fingerprint, max_causes), {})

    def explain(self, failure: str, evidence: Mapping[str, str]) -> list[dict]:
        """Ranked causal chains for ``failure`` given sensor ``evidence``.

        The graph does not change while the supervisor runs, so an answer is kept
        for the next failure with the same evidence, by every explainer of a graph
        with the same content (copies are handed out).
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


    def refined(self, causes: list[dict]) -> list[dict]:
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


    def explain_diagnosis(self, d: Any, deepest: list[str], source_of: dict[str, str],
                          diags: list[dict], sensors: Mapping[str, str]) -> None:
        """The ranked causal chains of the diagnosis against the evidence."""
        tax = self.kb.taxonomy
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
        d.causes = self.refined(d.causes)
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
                                     "evidence": [fact_reason(diags, known[0]) or "hand rule"]}]}]
            d.causes = first + rest

    def rule_out(self, d: Any, diags: list[dict], sensors: Mapping[str, str], eng: Any, episode: str) -> list[dict]:
        """Against the evidence: a learned conclusion every cause of which the discrete sensors
        rule out (part lost while the gripper is clamping a part) is withdrawn."""
        tax = self.kb.taxonomy
        ruled_out = sorted({str(f["failure"]) for f in diags if f.get("source") == "learned"
                            and self.ruled_out(str(f["failure"]), sensors)})
        if not ruled_out:
            return diags
        gone = [f for f in diags if f.get("source") == "learned" and
                any(tax.is_a(str(f["failure"]), r) for r in ruled_out if str(f["failure"]) in tax)]
        props = [f for f in eng.facts("recovery-proposal") if str(f.get("episode")) == episode]
        values = {(a, v) for r in ruled_out for s_ in (tax[r].attribute_sets or ()) for a, v in s_.items()}
        concl = [f for f in eng.facts("classification") if str(f.get("episode")) == episode
                 and (str(f.get("attribute")), str(f.get("value"))) in values]
        eng.retract([f["__index"] for f in gone + props + concl])
        diags = [f for f in diags if f not in gone]
        d.attributes = {a: v for a, v in d.attributes.items() if (a, v) not in values}
        why = ", ".join(f"{r} (every cause excluded by " + ", ".join(sorted(self.excluders(r, sensors))) + ")"
                        for r in ruled_out)
        d.set_aside = (d.set_aside + "; " if d.set_aside else "") + "ruled out by the sensors: " + why
        return diags

    def ruled_out(self, name: str, sensors: Mapping[str, str]) -> bool:
        """Whether the sensors exclude every causal link into ``name``."""
        links = [l for l in self.kb.causal if l.effect == name]
        return bool(links) and all(any(sensors.get(e.sensor) == e.value for e in l.excludes) for l in links)

    def excluders(self, name: str, sensors: Mapping[str, str]) -> set[str]:
        """The sensor readings that exclude causal links into ``name``."""
        return {str(e) for l in self.kb.causal if l.effect == name for e in l.excludes
                if sensors.get(e.sensor) == e.value}
