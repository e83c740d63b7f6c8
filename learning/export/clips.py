"""What the rule writers share: CLIPS symbols and numbers, intervals, a leaf rule's patterns.

Thresholds are written with ``repr(float)``, which CLIPS reads back as the
same double, so the rules classify exactly as ``predict`` does.
"""
from __future__ import annotations

import math
import re
from typing import Mapping

_SYMBOL = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*")


class NotASymbol(ValueError):
    """A class or attribute name that cannot be written as a CLIPS symbol."""


def rule_name(domain: str, n: int) -> str:
    return f"learned-{domain}-{n}"



def _symbol(text: str, what: str) -> str:
    """``text``, checked to be a CLIPS symbol (:class:`NotASymbol` naming ``what`` otherwise)."""
    if not _SYMBOL.fullmatch(text):
        raise NotASymbol(f"{what} {text!r} is not a CLIPS symbol (letters, digits, _ and -)")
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


