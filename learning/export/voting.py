"""A rule ensemble as CLIPS rules that vote: one rule per member leaf, and the tally that decides.

Every vote is a ``vote`` fact naming its rule, member, weight and support, so
``explain --event`` shows which rules voted for what.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

from learning.errors import NotFittedError
from learning.export.clips import _interval, _num, _patterns, _symbol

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
    of the leaves that voted and ``error`` 1 − the winner's share ``best / total`` of the summed
    weights (with ``label_map``, for each attribute, 1 − the share of the classes that agree on its value).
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
    out = [_header(model, domain, header)]
    out += _vote_rules(model, domain, names, operation)
    out.append(_tally_rule(model, domain, classes, label_map))
    return "\n\n".join(out) + "\n"


def _header(model, domain: str, header: str | None) -> str:
    """The file's comment lines: what the ensemble is and how many rules it takes."""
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
    if getattr(model, "near_", False):
        out.append(f";;; A member's vote counts d / (d + {model.nearness:g}) of its weight, d the episode's least distance "
                   "to the leaf's bounds in feature standard deviations (a value near a cut is uncertain).")
    if header:
        out += [f";;; {line}" for line in header.splitlines()]
    return "\n".join(out)


def _vote_rules(model, domain: str, names: list[str], operation: str | None) -> list[str]:
    """One rule per leaf of every member, asserting its weighted votes."""
    out = []
    first_feature = names[0]
    for v in model.votes(names):
        name = f"learned-{domain}-m{v.member}-{v.leaf}"
        qual = "; ".join(f"{f} in {_interval(lo, hi)}" for f, (lo, hi) in v.conditions.items()) or "any episode"
        votes = ", ".join(f"{c} {w}" for c, w in v.weights.items())
        lines = [f"(defrule {name}",
                 f'  "member {v.member}, leaf {v.leaf}: support {v.support}; votes {votes}; {qual}"']
        lines += _patterns(v.conditions, operation, first_feature)
        near = _nearness_lines(model, v.conditions, names)
        lines += near
        for c, w in v.weights.items():
            weight = f"(integer (+ (* {int(w)} ?near) 0.5))" if near else str(int(w))
            lines.append(f"  (assert (vote (episode ?e) (ensemble {domain}) (attribute class) (value {c}) "
                         f"(weight {weight}) (member {v.member}) (support {v.support}) (rule {name})))")
        lines[-1] += ")"
        out.append("\n".join(lines))
    return out


def _nearness_lines(model, conditions, names: list[str]) -> list[str]:
    """With ``weighting="nearness"``: the right-hand side lines that bind ``?near``, the factor
    ``d / (d + nearness)`` of the episode's least distance ``d`` to the leaf's bounds in feature
    standard deviations (the steps :meth:`RuleEnsemble._add_votes` takes); none for a leaf without
    conditions (its vote is whole) or a vote by plain shares."""
    if not getattr(model, "near_", False) or not conditions:
        return []
    index = {n: i for i, n in enumerate(names)}
    terms = []
    for k, (f, (lo, hi)) in enumerate(conditions.items(), 1):
        s = _num(model.feature_scale_[index[f]])
        if lo != -math.inf:
            terms.append(f"(/ (- ?v{k} {_num(lo)}) {s})")
        if hi != math.inf:
            terms.append(f"(/ (- {_num(hi)} ?v{k}) {s})")
    d = terms[0] if len(terms) == 1 else f"(min {' '.join(terms)})"
    return [f"  (bind ?d {d})", f"  (bind ?near (/ ?d (+ ?d {_num(model.nearness)})))"]


def _tally_rule(model, domain: str, classes: list[str], label_map) -> str:
    """The rule that sums the votes of an episode and asserts the winner's classification facts."""
    tally = f"learned-{domain}-tally"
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
    body += [f"  (bind ?best {classes[0]})", "  (bind ?bw ?w1)"]
    for i, c in enumerate(classes[1:], 2):
        body.append(f"  (if (> ?w{i} ?bw) then (bind ?bw ?w{i}) (bind ?best {c}))")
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
    return "\n".join(body)
