"""A CLIPS text read once: its tree (or why it cannot be read), and what the
checks derive from the tree, each worked out once however many checks ask.

The safety check of one file, the check of the files that load together and
the engine's load all look at the same text; a generated rule file of a
megabyte took a second to read, and was read three times over.
"""
from __future__ import annotations

import gc
from contextlib import contextmanager
from typing import Callable, Iterator

from .definitions import ClpDefinitions, definitions_in
from . import reader
from .reader import ClpSyntaxError, SList, read_forms
from .recursion import call_graph
from .reset_reach import reset_time_calls

__all__ = ["ReadText", "gc_paused"]


@contextmanager
def gc_paused() -> Iterator[None]:
    """Python's cyclic garbage collector held off for the block (as it was after).

    A tree of a text holds millions of lists and tokens, and none of them is
    in a cycle, but each full collection walks all of them: on ten generated
    files of 1.2 MB read together the collector took some 40 % of the check."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


class ReadText:
    """``text`` read with :func:`~kb.clp.reader.read_forms`: ``items`` its
    top-level forms, or None and ``error`` the syntax error."""

    __slots__ = ("text", "items", "error", "limit", "_memo")

    def __init__(self, text: str, limit: int | None = None):
        self.text = text
        # the tokens it may hold (:class:`~kb.clp.reader.ClpTooLarge` past them)
        self.limit = reader.MAX_TOKENS if limit is None else limit
        self._memo: dict[str, object] = {}
        try:
            with gc_paused():
                self.items: list | None = read_forms(text, limit)
            self.error: ClpSyntaxError | None = None
        except ClpSyntaxError as exc:
            self.items, self.error = None, exc

    @property
    def tokens(self) -> int:
        """The tokens the text was read from (none when it cannot be read)."""
        return self._derived("tokens", _count) if self.items is not None else 0

    def _derived(self, key: str, make: Callable[[list], object]):
        if key not in self._memo:
            with gc_paused():
                self._memo[key] = make(self.items)
        return self._memo[key]

    @property
    def definitions(self) -> ClpDefinitions:
        """The functions and templates the text defines (none when it cannot be read)."""
        if self.items is None:
            return ClpDefinitions()
        return self._derived("definitions", definitions_in)

    def graph(self, every: bool = False) -> dict[str, tuple[int, set[str]]]:
        """:func:`~kb.clp.recursion.call_graph` of the text (read it, never change it)."""
        return self._derived(f"graph {every}", lambda items: call_graph(items, every=every))

    def reset_calls(self) -> list[tuple[int, str, bool]]:
        """:func:`~kb.clp.reset_reach.reset_time_calls` of the text, handlers left out."""
        return self._derived("reset calls", reset_time_calls)


def _count(items: list) -> int:
    """The tokens :func:`~kb.clp.reader.read_forms` read ``items`` from (one walk, no recursion)."""
    n, stack = 0, [items]
    while stack:
        level = stack.pop()
        n += len(level)
        for x in level:
            if isinstance(x, SList):
                n += 1   # its '(' and ')', as read_forms counts them
                stack.append(x.items)
    return n
