"""The supervisor's decision window: from a failure's diagnosis to the recovery chosen.

Python's cyclic garbage collector runs whenever enough objects were allocated,
wherever the program is: a diagnosis allocates thousands (fact dicts, firing
records, journal rows), so a collection (0.1 to 0.5 ms, more for an older
generation) often fell inside the window between a deviation and the recovery
chosen. :func:`failure_window` holds the collector off for that window (and
gathers the failure's journal records in one batch); :func:`decision_made`
lets it run again as soon as the choice is made, and commits the records: the collection it would
have made happens after the choice, while the recovery starts, instead of
before it. Nothing else changes; a collector the program had turned off stays
off.
"""
from __future__ import annotations

import contextlib
import gc
from typing import Any, Iterator

from engine.journal.store import journal_batch, journal_flush

__all__ = ["failure_window", "deferred_gc", "decision_made"]

# per open window (innermost last): whether the collector was on when it opened
_WINDOWS: list[bool] = []


@contextlib.contextmanager
def deferred_gc() -> Iterator[None]:
    """A failure's decision window: no cyclic collection until :func:`decision_made`
    (or the window's end)."""
    was_on = gc.isenabled()
    gc.disable()
    _WINDOWS.append(was_on)
    try:
        yield
    finally:
        _WINDOWS.pop()
        if was_on:
            gc.enable()


@contextlib.contextmanager
def failure_window(journal: Any) -> Iterator[None]:
    """From a failure to its recovery: the failure's journal records in one batch
    (:meth:`~engine.journal.Journal.batch`), no cyclic collection (:func:`deferred_gc`);
    :func:`decision_made` ends both early."""
    with journal_batch(journal), deferred_gc():
        yield


def decision_made(journal: Any) -> None:
    """The recovery is chosen (or none, or the operator is asked): the failure's journal
    records are committed, and the collector runs again if it was on."""
    if _WINDOWS and _WINDOWS[-1]:
        gc.enable()
    journal_flush(journal)
