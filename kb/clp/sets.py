"""The safety check of a set of ``.clp`` files that load together
(:func:`check_set`): each file's own check, knowing the functions and
templates of all of them, then the recursions and the reset's reach through
the functions of several files. Each text is read once.
"""
from __future__ import annotations

from typing import Iterable, Sequence

from ..errors import Diagnostic
from .recursion import recursion_diagnostics
from .reset_reach import reset_call_diagnostics
from .safety import check_read
from .texts import ReadText, gc_paused

__all__ = ["check_set"]


def check_set(texts: Sequence[tuple[str, str]], allowed: Iterable[str] = frozenset()) -> list[Diagnostic]:
    """Every diagnostic of the ``(path, text)`` files loaded together, in their
    order (``allowed``: the Python functions the engine registers).

    >>> [d.code for d in check_set([("a.clp", "(deffunction f () (g))"), ("b.clp", "(deffunction g () (f))")])]
    ['KB407', 'KB407']
    """
    with gc_paused():
        return _check_set(texts, allowed)


def _check_set(texts: Sequence[tuple[str, str]], allowed: Iterable[str]) -> list[Diagnostic]:
    read = [(str(path), ReadText(text)) for path, text in texts]
    # deffunctions and templates of any file of the set count for all of them
    own: set[str] = set()
    templates: dict[str, set[str]] = {}
    for _, r in read:
        defs = r.definitions
        own |= set(defs.functions)
        for name, slots in defs.templates.items():
            templates.setdefault(name, set()).update(slots)
    allowed = frozenset(allowed)
    functions = frozenset(own)
    diags: list[Diagnostic] = []
    for path, r in read:
        diags.extend(check_read(r, path, allowed=allowed, deffunctions=functions, templates=templates))
    readable = [(path, r) for path, r in read if r.items is not None]
    # recursion, and what a reset may reach, through functions of several files
    seen = {(d.path, d.line, d.code) for d in diags}
    found = recursion_diagnostics([(path, r.graph()) for path, r in readable]) + reset_call_diagnostics(
        [(path, r.items) for path, r in readable], allowed,
        graphs=[r.graph(every=True) for _, r in readable], roots=[r.reset_calls() for _, r in readable])
    diags.extend(d for d in found if (d.path, d.line, d.code) not in seen)
    return diags
