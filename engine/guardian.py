"""The guarded process's side of the guardian of ``cellsup run`` (see
:func:`engine.clips.sandbox.guarded`): the notes it sends.

In a process the guardian started, :data:`WATCH_FD` is the write end of a pipe
to it: the engine writes one line when a run of the rules or a load of rule
files starts and ends and which rule files it holds, and the journal when a
run opens or closes, so that the guardian can time them, name the files of a
fault and close the runs a dead child left open. Elsewhere every note is a
no-op. This module imports nothing: both the CLIPS engine and the journal
use it, and the guardian imports the journal.

>>> run_started()   # no guardian: nothing happens
"""
from __future__ import annotations

import json
import os

__all__ = ["WATCH_FD", "note", "note_files", "note_journal_run", "load_started", "load_ended",
           "run_started", "run_ended"]

#: The pipe to the guardian, in a process :func:`~engine.clips.sandbox.guarded`
#: started (else None).
WATCH_FD: int | None = None


def note(message: str) -> None:
    """Tell the guardian ``message`` (one line), if there is one."""
    if WATCH_FD is not None:
        _say(message.encode() + b"\n")


def note_files(files) -> None:
    """Tell the guardian which rule files the engine is about to hold (JSON, so
    that no character of a path can end the line or forge another note)."""
    if WATCH_FD is not None:
        _say(b"F " + json.dumps([str(f) for f in files]).encode() + b"\n")


def note_journal_run(path: str, run: int, *, open_: bool) -> None:
    """Tell the guardian that run ``run`` of the journal at ``path`` opened (or
    closed): one the process leaves open when it dies, the guardian closes."""
    if WATCH_FD is not None:
        _say(b"J " + json.dumps([path, int(run), bool(open_)]).encode() + b"\n")


def load_started() -> None:
    """A load of rule files starts (the guardian times it)."""
    if WATCH_FD is not None:
        _say(b"L\n")


def load_ended() -> None:
    if WATCH_FD is not None:
        _say(b"M\n")


def run_started() -> None:
    """A run of the rules starts (the guardian times it). Costs one write."""
    if WATCH_FD is not None:
        _say(b"R\n")


def run_ended() -> None:
    if WATCH_FD is not None:
        _say(b"E\n")


def _say(data: bytes) -> None:
    try:
        os.write(WATCH_FD, data)
    except OSError:
        pass
