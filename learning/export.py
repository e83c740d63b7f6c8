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

import math
import re
from typing import Mapping, Sequence

from learning.errors import NotFittedError

__all__ = ["export_ensemble", "export_rules", "rule_name"]

_SYMBOL = re.compile(r"^[A-Za-z][A-Za-z0-9_\-]*$")


def rule_name(domain: str, n: int) -> str:
    return f"learned-{domain}-{n}"


def _symbol(text: str, what: str) -> str:
    if not _SYMBOL.match(text):
        raise ValueError(f"{what} {text!r} is not a CLIPS symbol (letters, digits, _ and -)")
    return text


def _num(v: float) -> str:
    return repr(float(v))


def _interval(lo: float, hi: float) -> str:
    a = "]-inf" if lo == -math.inf else f"[{lo:.6g}"
    b = "+inf[" if hi == math.inf else f"{hi:.6g}["
    return f"{a}, {b}"


def _patterns(conditions, operation: str | None, first_feature: str) -> list[str]:
    """A leaf rule's left-hand side: the operation's deviation (when scoped), one ``feature``
    pattern per feature on the leaf's path with its interval test, then ``=>``."""
    lines = []
    if operation is not None:
        lines.append(f"  (deviation (episode ?e) (operation {operation}))")
    if not conditions:
        lines.append(f"  (feature (episode ?e) (name {first_feature}))")
    for k, (f, (lo, hi)) in enumerate(conditions.items(), 1):
        tests = []
        if lo != -math.inf:
            tests.append(f"&:(>= ?v{k} {_num(lo)})")
        if hi != math.inf:
            tests.append(f"&:(< ?v{k} {_num(hi)})")
        lines.append(f"  (feature (episode ?e) (name {f}) (value ?v{k}{''.join(tests)}))")
    lines.append("  =>")
    return lines


def export_rules(model, domain: str, feature_names: Sequence[str] | None = None,
                 label_map: Mapping[str, Mapping[str, str]] | None = None, header: str | None = None,
                 operation: str | None = None) -> str:
    """The ``.clp`` text of ``model``'s leaves (see the module docstring).

    ``model`` is a fitted :class:`~learning.condis.Condis` or :class:`~learning.skil.Skil`;
    ``feature_names`` name its columns (the engine's feature fact names);
    ``operation`` scopes every rule to the deviations of that operation.
    """
    if not hasattr(model, "tree_"):
        raise NotFittedError("export_rules needs a fitted model")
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


def _mapped_errors(counts: Mapping[str, int], conclusion: Mapping[str, str],
                   label_map: Mapping[str, Mapping[str, str]], default: float) -> dict[str, float]:
    """Per attribute of a flat leaf's mapped conclusion: the share of the leaf's training examples
    whose label says otherwise for it (a leaf of collisions and obstructions is sure of behavior =
    failure, not of the failure type)."""
    total = sum(counts.values())
    if not total:
        return {a: default for a in conclusion}
    return {a: sum(n for c, n in counts.items() if (label_map.get(c) or {}).get(a) != v) / total
            for a, v in conclusion.items()}


#: the ensemble's tally runs after every vote of the episode is in (the votes keep salience 0),
#: before recovery (salience -100) looks at the diagnoses
TALLY_SALIENCE = -50


def export_ensemble(model, domain: str, feature_names: Sequence[str] | None = None,
                    label_map: Mapping[str, Mapping[str, str]] | None = None, header: str | None = None,
                    operation: str | None = None) -> str:
    """The ``.clp`` text of a :class:`~learning.ensemble.RuleEnsemble`: rules that vote, and the tally.

    Each leaf of each member is a rule ``learned-<domain>-m<member>-<leaf>``
    asserting one ``vote`` fact per class it votes for (weight, member, its
    support). The rule ``learned-<domain>-tally`` (salience
    :data:`TALLY_SALIENCE`) sums the weights per class, in whole numbers, and
    asserts the winner as ``classification`` facts (``class``, or the label's
    attribute values with ``label_map``) with ``support`` the training examples
    of the leaves that voted and ``error`` 1 − the margin ``(best − second) / total``.
    """
    if not hasattr(model, "members_"):
        raise NotFittedError("export_ensemble needs a fitted ensemble")
    _symbol(domain, "domain name")
    if operation is not None:
        _symbol(operation, "operation name")
    names = list(feature_names) if feature_names is not None else model._feature_names()
    for name in names:
        _symbol(name, "feature name")
    classes = [_symbol(str(c), "class") for c in model.classes_]
    stats = model.statistics()
    s = model.settings()
    tally = f"learned-{domain}-tally"
    out = [
        f";;; learned-{domain}.clp: a rule ensemble learned by cellsup ({s['ensemble']} of {stats['members']} "
        f"CONDIS trees: stop={s['stop']}, transform_features={s['transform_features']}, "
        f"partition={s['partition']}, max_features={s['max_features']}).",
        ";;; Generated file: never edit by hand; relearn with `cellsup learn --ensemble`.",
        f";;; {stats['rules']} voting rules ({stats['rules_per_member']:.1f} per member) and one tally rule, "
        f"{tally}: the class with the largest summed vote weight wins.",
    ]
    if header:
        out += [f";;; {line}" for line in header.splitlines()]
    out = ["\n".join(out)]
    first_feature = names[0]
    for v in model.votes(names):
        name = f"learned-{domain}-m{v.member}-{v.leaf}"
        qual = "; ".join(f"{f} in {_interval(lo, hi)}" for f, (lo, hi) in v.conditions.items()) or "any episode"
        votes = ", ".join(f"{c} {w}" for c, w in v.weights.items())
        lines = [f"(defrule {name}",
                 f'  "member {v.member}, leaf {v.leaf}: support {v.support}; votes {votes}; {qual}"']
        lines += _patterns(v.conditions, operation, first_feature)
        for c, w in v.weights.items():
            lines.append(f"  (assert (vote (episode ?e) (ensemble {domain}) (attribute class) (value {c}) "
                         f"(weight {int(w)}) (member {v.member}) (support {v.support}) (rule {name})))")
        lines[-1] += ")"
        out.append("\n".join(lines))
    body = [f"(defrule {tally}",
            '  "the ensemble decides: the class with the largest summed vote weight (ties: the first listed)"',
            f"  (declare (salience {TALLY_SALIENCE}))",
            f"  (vote (episode ?e) (ensemble {domain}))",
            f"  (not (classification (episode ?e) (rule {tally})))",
            "  =>",
            "  (bind ?support 0)",
            f"  (do-for-all-facts ((?v vote)) (and (eq ?v:episode ?e) (eq ?v:ensemble {domain}))",
            "    (bind ?support (+ ?support ?v:support)))"]
    for i, c in enumerate(classes, 1):
        body += [f"  (bind ?w{i} 0)",
                 f"  (do-for-all-facts ((?v vote)) (and (eq ?v:episode ?e) (eq ?v:ensemble {domain}) "
                 f"(eq ?v:value {c}))",
                 f"    (bind ?w{i} (+ ?w{i} ?v:weight)))"]
    body += [f"  (bind ?best {classes[0]})", "  (bind ?bw ?w1)", "  (bind ?sw 0)"]
    for i, c in enumerate(classes[1:], 2):
        body.append(f"  (if (> ?w{i} ?bw) then (bind ?sw ?bw) (bind ?bw ?w{i}) (bind ?best {c}) "
                    f"else (if (> ?w{i} ?sw) then (bind ?sw ?w{i})))")
    body.append(f"  (bind ?total (+ 0 {' '.join(f'?w{i}' for i in range(1, len(classes) + 1))}))")

    def assert_fact(a, value, error):
        return (f"(assert (classification (episode ?e) (attribute {_symbol(a, 'attribute')}) (value {value}) "
                f"(rule {tally}) (support ?support) (error {error})))")

    flat = getattr(model, "attribute", "class")
    if label_map is None:
        body.append("  " + assert_fact(flat, "?best", "(- 1.0 (/ ?bw (max ?total 1)))"))
    else:
        # each attribute's error: the share of the vote weight of classes that say otherwise for it
        body.append("  (switch ?best")
        for c in classes:
            facts = label_map.get(c) or {flat: c}
            body.append(f"    (case {c} then")
            for a, val in facts.items():
                agree = [f"?w{i}" for i, o in enumerate(classes, 1)
                         if (label_map.get(o) or {flat: o}).get(a) == val]
                err = f"(- 1.0 (/ (+ 0 {' '.join(agree)}) (max ?total 1)))"
                body.append(f"      {assert_fact(a, _symbol(str(val), 'attribute value'), err)}")
            body[-1] += ")"
        body[-1] += ")"
    body[-1] += ")"
    out.append("\n".join(body))
    return "\n\n".join(out) + "\n"
