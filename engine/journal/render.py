"""The journal's answers as text: :func:`render_explanation` (``cellsup explain --event``) and the truth lines."""
from __future__ import annotations

import json
from typing import Any, Mapping

__all__ = ["render_explanation", "render_truth"]


def _fmt(v: Any, nd: int = 2) -> str:
    if isinstance(v, float):
        return f"{v:.{nd}f}"
    return str(v)



def _vote_lines(votes: list[dict], shown: int = 8) -> list[str]:
    """Per value voted for: the summed weight, how many rules voted for it, and the heaviest rules."""
    if not votes:
        return []
    by_value: dict[str, list[dict]] = {}
    for v in votes:
        by_value.setdefault(str(v.get("value")), []).append(v)
    total = sum(int(v.get("weight") or 0) for v in votes)
    lines = [f"votes of the ensemble ({len({v.get('rule') for v in votes})} rules, total weight {total}):"]
    for value, vs in sorted(by_value.items(), key=lambda kv: -sum(int(v.get("weight") or 0) for v in kv[1])):
        w = sum(int(v.get("weight") or 0) for v in vs)
        heavy = sorted(vs, key=lambda v: -int(v.get("weight") or 0))
        names = ", ".join(f"{v['rule']} ({v.get('weight')})" for v in heavy[:shown])
        more = f", {len(heavy) - shown} more" if len(heavy) > shown else ""
        lines.append(f"  {vs[0].get('attribute')} = {value}: weight {w} ({100 * w / max(total, 1):.0f}%) "
                     f"from {len(vs)} rules: {names}{more}")
    return lines


def _detection_lines(ex: Mapping[str, Any]) -> list[str]:
    """How the failure was detected: a band breach, a monitor condition, bad signal, a condition or a fault."""
    lines: list[str] = []
    det = ex.get("detection")
    if det and det.get("kind") == "signal":
        lines.append(f"detected: the force/torque signal went bad at sample {det.get('sample')}: "
                     f"{det.get('name')} (signal health, judged by the low-level monitor)")
    elif det and det.get("kind") == "condition":
        lines.append(f"detected: the low-level monitor's condition {det.get('name')} held at sample "
                     f"{det['sample']}: {det['channel']} {_fmt(det.get('value'))} > {_fmt(det.get('high'))}"
                     f" (by {_fmt(det.get('amount'))})")
    elif det and det.get("value") is not None:
        side = "above high" if det.get("high") is not None and det["value"] > det["high"] else "below low"
        bound = det.get("high") if side == "above high" else det.get("low")
        lines.append(f"detected: {det['channel']} left the nominal band at sample {det['sample']}: "
                     f"{_fmt(det.get('value'))} {side} {_fmt(bound)} (by {_fmt(det.get('amount'))})")
    elif det:
        lines.append(f"detected: {det.get('channel')} at sample {det.get('sample')}")
    else:
        first = next((e for e in ex.get("timeline", []) if e["kind"] == "failure"), None)
        d = (first or {}).get("data", {})
        what = {"precondition": "a precondition does not hold before the node runs",
                "effect": "an intended effect is not confirmed after the node ran",
                "fault": "the cell reported a fault"}.get(d.get("symptom"), d.get("symptom"))
        if first is not None:
            detail = d.get("detection") or {}
            lines.append(f"detected: {what}: " + (", ".join(detail.get("unmet", [])) or
                                                   f"{detail.get('fault')} ({detail.get('message')})"))
    return lines


def _classification_lines(ex: Mapping[str, Any]) -> list[str]:
    """Each attribute concluded, by which rule and from which facts, and what it generalises to."""
    lines: list[str] = []
    general = list(dict.fromkeys(str(c["value"]) for c in ex.get("classification", [])
                                 if c.get("rule") == "diag-generalise"))
    if ex.get("classification"):
        lines.append("classified:")
        seen = set()
        for c in ex["classification"]:
            key = (c.get("attribute"), str(c.get("value")), c.get("rule"))
            if c.get("rule") == "diag-generalise" or key in seen:
                continue
            seen.add(key)
            by = f"by rule {c['rule']}" if c.get("rule") else f"by the {c.get('source') or 'operator'}"
            sup = f" (support {c['support']}, error {_fmt(c['error'])})" if c.get("support") is not None else ""
            facts = []
            for f in c.get("facts", [])[:4]:
                t = f.get("__template")
                if t == "feature":
                    facts.append(f"{f.get('name')}={_fmt(f.get('value'))}")
                elif t == "sensor":
                    facts.append(f"{f.get('name')}={f.get('value')}")
                elif t == "world":
                    facts.append("world " + " ".join([str(f.get("relation"))] + [str(a) for a in f.get("args") or []]))
                elif t == "deviation" and f.get("kind") in ("precondition", "intended-effect"):
                    facts.append(f"{f.get('kind')} not met: " + " ".join(str(a) for a in f.get("literal") or []))
                elif t == "deviation":
                    facts.append(f"deviation {f.get('kind')} on {f.get('channel')} at sample {f.get('sample')}")
                elif t == "classification":
                    facts.append(f"{f.get('attribute')}={f.get('value')}")
                elif t in ("plan-node", "taxonomy-node", "taxonomy-attribute", "condition"):
                    continue  # structure, not evidence
                elif t:
                    facts.append(t)
            lines.append(f"  {c['attribute']} = {c['value']}  {by}{sup}"
                         + (f"  from {'; '.join(facts)}" if facts else ""))
        if general:
            lines.append("  generalised to: " + ", ".join(general))
    return lines


def _recovery_lines(ex: Mapping[str, Any]) -> list[str]:
    """Each recovery tried: the strategy, why it was chosen, the alternatives, the outcome."""
    lines: list[str] = []
    for r in ex.get("recovery") or []:
        where = f" at {r['node']}" if r.get("node") else ""
        if not r.get("strategy"):
            lines.append(f"recovery{where}: none (attempt {r.get('attempt')}): {r.get('reason')} -> escalated")
            continue
        alt = [a for a in r.get("alternatives") or [] if a.get("strategy") != r.get("strategy")]
        alt_txt = (", alternatives " + ", ".join(f"{a.get('strategy')} ({_fmt(a.get('priority'), 0)})" for a in alt)) if alt else ""
        if r.get("source") == "operator":
            why = "chosen by the operator"
        else:
            why = (f"priority {_fmt(r.get('priority'), 0)}" + (f", rule {r['rule']}" if r.get("rule") else "")
                   + f": {r.get('reason')}")
        lines.append(f"recovery{where}: {r.get('strategy')} (attempt {r.get('attempt')}), {why}{alt_txt}"
                     f" -> {r.get('outcome')}")
    return lines


def render_explanation(ex: Mapping[str, Any]) -> str:
    """A readable account of :func:`explain_event`'s answer."""
    ev = ex["event"]
    lines = [f"event {ev['id']} ({ev['kind']}) in run {ev['run']}"
             + (f", plan {ex['run']['plan']}" if ex.get("run") else "")
             + (f": node {ex['node']}" if ex.get("node") else "")
             + (f", operation {ex['operation']}" if ex.get("operation") else "")]
    if ex.get("episode") is None:
        lines.append(f"  not part of a failure episode; data: {json.dumps(ev['data'], sort_keys=True)}")
        return "\n".join(lines)
    lines += _detection_lines(ex)
    lines += _classification_lines(ex)
    lines += _vote_lines(ex.get("votes") or [])
    dg = ex.get("diagnosis")
    if dg:
        levels = dg.get("levels") or []
        lines.append(f"diagnosis ({dg.get('source')}): " + (" < ".join(levels) if levels else str(dg.get("summary"))))
        if dg.get("family"):
            lines.append(f"  failure {dg.get('failure')} (family {dg.get('family')}, detail level {dg.get('level')})")
    for i, ch in enumerate(ex.get("causes") or []):
        if i >= 3:
            break
        nodes = ch.get("nodes") or []
        ev_txt = []
        for lj in ch.get("links", []):
            if lj.get("evidence"):
                ev_txt.append(f"{lj.get('cause')}->{lj.get('effect')} {lj.get('status')} by "
                              + ", ".join(str(x) for x in lj["evidence"]))
        lines.append(f"{'cause' if i == 0 else '  or'}: " + " -> ".join(nodes)
                     + f"  (score {_fmt(ch.get('score'))})" + (f"; {'; '.join(ev_txt)}" if ev_txt else ""))
    lines += _recovery_lines(ex)
    if ex.get("outcome"):
        lines.append(f"outcome: {ex['outcome']}")
    if ex.get("truth"):
        lines.extend(render_truth(ex["truth"], ex.get("diagnosis"), ex.get("causes")))
    return "\n".join(lines)


def render_truth(t: Mapping[str, Any], diagnosis: Mapping[str, Any] | None = None,
                 causes: list | None = None) -> list[str]:
    """Lines showing what really happened (the simulation's labels) beside the conclusion."""
    attrs = t.get("attributes") or {}
    what = "a real failure" if t.get("failure") else "no real failure (a false stop)"
    lines = [f"truth (simulation, node {t.get('node')} attempt {t.get('attempt')}): {what}"
             + (f", {t.get('label')}" if t.get("failure") and t.get("label") else "")]
    shown = {k: v for k, v in sorted(attrs.items()) if k not in ("behavior",)}
    if shown:
        lines.append("  labels: " + ", ".join(f"{k}={v}" for k, v in shown.items()))
    for prov in t.get("provoked") or []:
        lines.append(f"  provoked: {prov.get('kind')} (onset sample {prov.get('onset')})"
                     + (f", {prov.get('motion')} object" if prov.get("motion") else ""))
    for f in t.get("faults") or []:
        lines.append(f"  system fault injected: {f.get('kind')} (onset sample {f.get('onset')})")
    if t.get("cause"):
        lines.append(f"  real cause: {t['cause']}")
    if diagnosis:
        got = (diagnosis.get("attributes") or {}).get("failure_type") or diagnosis.get("failure")
        lines.append(f"  supervisor concluded: {got}" + (f" (real: {t.get('failure_type')})"
                                                          if t.get("failure_type") else ""))
    root = next((c["nodes"][0] for c in causes or [] if c.get("nodes")), None)
    if root and t.get("cause"):
        lines.append(f"  cause concluded: {root} ({'right' if root == t['cause'] else 'real: ' + t['cause']})")
    if t.get("link") == "later":
        lines.append("  (detected at a later node than where it happened)")
    return lines
