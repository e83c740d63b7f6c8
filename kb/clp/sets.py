"""The safety check of a set of ``.clp`` files that load together
(:func:`check_set`): each file's own check, knowing the functions and
templates of all of them, then the recursions and the reset's reach through
the functions of several files. Each text is read once, and the set has one
time budget (``KB311``) and one budget of tokens (``KB301``).
"""
from __future__ import annotations

from typing import Iterable, Sequence

from ..errors import Diagnostic
from . import reader
from .reader import ClpTooLarge
from .recursion import recursion_diagnostics
from .reset_reach import reset_call_diagnostics
from . import safety
from .safety import OutOfTime, _Clock, check_read
from .texts import ReadText, gc_paused

__all__ = ["check_set", "MAX_SET_TOKENS"]

#: Tokens the files loaded together may hold: their trees are all held at
#: once (some 70 bytes a token: two files at the limit took 340 MB), and each
#: file alone may hold :data:`~kb.clp.reader.MAX_TOKENS` (ten generated 1.2 MB rule files hold
#: 2.7 million; the shipped rules some 12,000).
MAX_SET_TOKENS = 4_000_000


def check_set(texts: Sequence[tuple[str, str]], allowed: Iterable[str] = frozenset()) -> list[Diagnostic]:
    """Every diagnostic of the ``(path, text)`` files loaded together, in their
    order (``allowed``: the Python functions the engine registers).

    >>> [d.code for d in check_set([("a.clp", "(deffunction f () (g))"), ("b.clp", "(deffunction g () (f))")])]
    ['KB407', 'KB407']
    """
    with gc_paused():
        return _check_set(texts, allowed)


def _check_set(texts: Sequence[tuple[str, str]], allowed: Iterable[str]) -> list[Diagnostic]:
    clock = _Clock(safety.CHECK_SECONDS)   # one budget for the whole set, read when it starts (tests lower it)
    read: list[tuple[str, ReadText]] = []
    over: list[Diagnostic] = []
    left = MAX_SET_TOKENS
    for path, text in texts:
        r = ReadText(text, min(reader.MAX_TOKENS, left))
        if isinstance(r.error, ClpTooLarge) and r.limit < reader.MAX_TOKENS:
            over.append(Diagnostic(str(path), r.error.line, "KB301", (
                f"the files loaded together hold more than {MAX_SET_TOKENS:,} tokens, and this one goes past "
                f"them: the check holds every file's tree at once (load fewer or smaller files together)")))
            continue
        left -= r.tokens
        read.append((str(path), r))
    if over:
        return over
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
        diags.extend(check_read(r, path, allowed=allowed, deffunctions=functions, templates=templates,
                                clock=clock))
    readable = [(path, r) for path, r in read if r.items is not None]
    # recursion, and what a reset may reach, through functions of several files
    seen = {(d.path, d.line, d.code) for d in diags}
    try:
        clock.check()
        found = recursion_diagnostics([(path, r.graph()) for path, r in readable])
        clock.check()
        found += reset_call_diagnostics(
            [(path, r.items) for path, r in readable], allowed,
            graphs=[r.graph(every=True) for _, r in readable], roots=[r.reset_calls() for _, r in readable])
    except OutOfTime:
        return diags + [Diagnostic(read[-1][0] if read else "<input>", None, "KB311", (
            f"the safety check of the files loaded together took more than its time budget of "
            f"{clock.seconds:g} s; they are refused (load fewer or smaller files together)"))]
    diags.extend(d for d in found if (d.path, d.line, d.code) not in seen)
    return diags
