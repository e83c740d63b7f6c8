"""Rule export: a learned tree or hierarchy as a readable ``.clp`` file of ``defrule``s.

One rule per leaf, named ``learned-<domain>-<n>`` (n = the leaf's number in
tree order, as in :meth:`~learning.condis.Condis.rules`). Its conditions
match the ``feature`` facts the engine asserts for an episode (one pattern per
feature on the leaf's path, an interval test ``(>= ?v lo)`` / ``(< ?v hi)``,
the same half-open intervals ``predict`` uses); its actions assert one
``classification`` fact per attribute of the leaf's description, with the
rule name, the leaf's support and that attribute's training error at the
leaf. The qualitative values (feature and interval) and the leaf's overall
training error are in a comment and in the rule's documentation string.

Thresholds are written with ``repr(float)``, which CLIPS reads back as the
same double, so the rules classify exactly as ``predict`` does. A flat
CONDIS model asserts attribute ``class`` (its ``attribute`` parameter), or,
given a domain spec's ``label_map``, the attribute values of the predicted
label. The file uses only ``>=``, ``<``, ``and`` and ``assert``: it passes
``kb.clp``.

With ``operation=OP`` every rule's first pattern is ``(deviation (episode ?e)
(operation OP))``: the rules of several operations can be loaded together and
each classifies only the deviations of its own operation (the transfer's rules
never classify an approach-ungrasp trace).

>>> import numpy as np
>>> from learning.condis import Condis
>>> X = np.r_[np.zeros((5, 1)), np.ones((5, 1))]; y = ["normal"] * 5 + ["collision"] * 5
>>> print(export_rules(Condis(stop="R1.1").fit(X, y), "toy", ["mean_Fz_2of3"]).split("\\n\\n")[1])
(defrule learned-toy-1
  "leaf 1: support 5, training error 0.00; mean_Fz_2of3 in ]-inf, 0.5["
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(< ?v1 0.5)))
  =>
  (assert (classification (episode ?e) (attribute class) (value normal)
                          (rule learned-toy-1) (support 5) (error 0.0))))
"""
from __future__ import annotations

from typing import Mapping, Sequence

from learning.errors import NotFittedError
from learning.export.clips import _interval, _mapped_errors, _patterns, _symbol, rule_name
from learning.export.voting import export_ensemble


def export_rules(model, domain: str, feature_names: Sequence[str] | None = None,
                 label_map: Mapping[str, Mapping[str, str]] | None = None, header: str | None = None,
                 operation: str | None = None) -> str:
    """The ``.clp`` text of ``model``'s leaves (see the module docstring).

    ``model`` is a fitted :class:`~learning.condis.Condis` or :class:`~learning.skil.Skil`
    (a Condis that answers by a vote of trees is written as :func:`export_ensemble` writes it);
    ``feature_names`` name its columns (the engine's feature fact names);
    ``operation`` scopes every rule to the deviations of that operation.
    """
    if not hasattr(model, "tree_"):
        raise NotFittedError("export_rules needs a fitted model")
    if getattr(model, "ensemble_", None) is not None:  # a Condis that answers by its vote: the vote's rules
        why = f"the vote of Condis (members=auto): {model.settings()['members_chosen_by']}" \
            if model.members_choice_ is not None else f"Condis(members={model.members_})"
        return export_ensemble(model.ensemble_, domain, feature_names, label_map=label_map, operation=operation,
                               header="\n".join(x for x in (why, header) if x))
    _symbol(domain, "domain name")
    if operation is not None:
        _symbol(operation, "operation name")
    rules = model.rules(feature_names)
    flat_attr = getattr(model, "attribute", None) if not hasattr(model, "spec_") else None
    if hasattr(model, "settings"):
        chosen = model.settings()
        conf = ", ".join(f"{k}={chosen[k]}" for k in ("stop", "transform_features", "partition"))
        if chosen["stop"] == "R1.2":
            conf += f", confidence={chosen['confidence']:g}"
        if chosen.get("chosen_by"):
            conf += f"; chosen by {chosen['chosen_by']}"
        if chosen.get("members_chosen_by"):  # a Condis that weighed a vote of trees and kept the tree
            conf += f"; rather than a {chosen['members_chosen_by']}"
    else:
        params = model.get_params()
        conf = ", ".join(f"{k}={params[k]}" for k in ("stop", "transform_features", "partition") if k in params)
    stats = model.statistics()
    out = [
        f";;; learned-{domain}.clp: rules learned by cellsup ({type(model).__name__}: {conf}).",
        ";;; Generated file: never edit by hand; relearn with `cellsup learn`.",
        f";;; {stats['rules']} rules, {stats['decisions']} decisions, {stats['tree_nodes']} tree nodes.",
    ]
    if header:
        out += [f";;; {line}" for line in header.splitlines()]
    out = ["\n".join(out)]
    names = list(feature_names) if feature_names is not None else model._feature_names()
    for name in names:
        _symbol(name, "feature name")
    first_feature = names[0]
    nodes = {n.id: n for n in model.tree_.walk()}
    for r in rules:
        name = rule_name(domain, r.number)
        qual = "; ".join(f"{f} in {_interval(lo, hi)}" for f, (lo, hi) in r.conditions.items()) or "any episode"
        lines = [f"(defrule {name}",
                 f'  "leaf {r.number}: support {r.support}, training error {r.error:.2f}; {qual}"']
        lines += _patterns(r.conditions, operation, first_feature)
        conclusion = dict(r.conclusion)
        errors = dict(r.attribute_error)
        if flat_attr is not None and label_map is not None:
            label = conclusion.get(flat_attr)
            if label in label_map:
                conclusion = dict(label_map[label])
                errors = _mapped_errors(nodes[r.node_id].counts.get(flat_attr, {}), conclusion, label_map,
                                        errors.get(flat_attr, r.error))
        for a, v in conclusion.items():
            lines.append(f"  (assert (classification (episode ?e) (attribute {_symbol(a, 'attribute')}) "
                         f"(value {_symbol(str(v), 'attribute value')})")
            lines.append(f"                          (rule {name}) (support {r.support}) "
                         f"(error {round(errors.get(a, r.error), 4)!r})))")
        lines[-1] += ")"
        out.append("\n".join(lines))
    return "\n\n".join(out) + "\n"
