"""Abstention: a diagnosis stops at the taxonomy level its learned evidence supports.

A learned conclusion is trusted as far as :func:`confidence` (the Laplace estimate of
its rule's accuracy) allows; :func:`abstain` drops the attribute values below the
diagnoser's ``min_confidence``, and every value below them in the operation's
hierarchy of attributes (:func:`level_order`), so the human operator is asked from
that level down.
"""
from __future__ import annotations

from typing import Any, Mapping

__all__ = ["confidence", "level_order", "abstain"]


def confidence(fact: Mapping[str, Any]) -> float:
    """How far a learned conclusion can be trusted: the Laplace estimate of its rule's accuracy
    for that attribute, ``(support · (1 − error) + 1) / (support + 2)``; for an ensemble's tally
    (rule ``learned-<domain>-tally``, whose error is 1 − the vote share of the value) that share
    itself, the confidence ``evaluate`` ranks the ensemble's answers by."""
    err = min(max(float(fact.get("error") or 0.0), 0.0), 1.0)
    rule = str(fact.get("rule") or "")
    if rule.startswith("learned-") and rule.endswith("-tally"):
        return 1.0 - err
    n = max(float(fact.get("support") or 0), 0.0)
    return (n * (1.0 - err) + 1.0) / (n + 2.0)


def level_order(kb: Any, operation: str | None, attributes) -> list[str]:
    """The attributes in the order of the operation's hierarchy: top level first, then what each
    value enables (attributes the domain does not order come last)."""
    spec = kb.domain_for(operation) if operation else None
    if spec is None:
        return sorted(attributes)
    order = list(spec.top_level)
    for a in order:
        for attr, _value, enabled in spec.enabling:
            if attr == a:
                order += [e for e in enabled if e not in order]
    return [a for a in order if a in attributes] + sorted(a for a in attributes if a not in order)


def abstain(kb: Any, d: Any, best: dict[str, dict], cls: list[dict], diags: list[dict], eng: Any,
            episode: str, *, min_confidence: float, min_support: float) -> tuple[str, list[dict], list[dict]]:
    """Drop the attribute values below ``min_confidence`` and every value below them in the
    hierarchy (their classification facts are retracted, so the diagnosis stops at the level
    above). Returns the reason for the operator ("" when all were confident enough) and the
    classification and diagnosis facts that remain."""
    if min_confidence <= 0 or not best:
        return "", cls, diags
    order = level_order(kb, d.operation, best)
    enabled_by: dict[str, set[str]] = {}
    spec = kb.domain_for(d.operation) if d.operation else None
    for attr, _value, enabled in (spec.enabling if spec is not None else []):
        for e in enabled:
            enabled_by.setdefault(e, set()).add(attr)
    dropped: list[str] = []
    first = None
    top = best.get("behavior")
    if top is not None and str(top.get("value")) == "normal" and float(top.get("support") or 0) < min_support:
        # "normal" dismisses a deviation the monitor saw: not on the word of fewer than
        # min_support training examples
        dropped = list(order)
        first = ("behavior", confidence(top))
    for a in order if not dropped else ():
        c = confidence(best[a])
        if c < min_confidence or enabled_by.get(a, set()) & set(dropped):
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
    tax = kb.taxonomy
    on_taxonomy = {k for node in tax for s_ in (node.attribute_sets or ()) for k in s_}
    if not set(dropped) & on_taxonomy:
        # only descriptive values (object size, weight ...) were unsure: the diagnosis keeps its level
        note = f"not confident enough, withdrawn: {', '.join(dropped)} (confidence of {a} {c:.2f})"
        d.set_aside = (d.set_aside + "; " if d.set_aside else "") + note
        return "", [f for f in cls if str(f.get("attribute")) not in dropped], diags
    if a == "behavior" and str(top.get("value")) == "normal" and c >= min_confidence:
        reason = (f"the learned rules call the trace normal on {float(top.get('support') or 0):g} training "
                  f"examples, fewer than {min_support:g}: not enough to dismiss the deviation")
    else:
        reason = (f"not confident enough from {a} down (confidence {c:.2f} below {min_confidence:g}): "
                  f"the learned rules stop at the level above")
    return reason, [f for f in cls if str(f.get("attribute")) not in dropped], diags
