"""Disposable child processes for CLIPS work that may crash, hang or exhaust memory:
the trial loads in a confined child (:mod:`engine.clips.trial`, re-exported
here), and the guardian of ``cellsup run``, ``kb shell`` and ``cellsup
evaluate --rules`` (:func:`guarded`).
"""
from __future__ import annotations

import json
import os
import select
import signal
import sys
import time

from kb.errors import escape_controls, escape_name

from .. import guardian
from ..errors import BudgetError, RuleError
from .loading import builtin_rule_files
from .trial import _SIGNALS, AVAILABLE, LoadBudget, _limit_memory, _vm_bytes, probe_load

__all__ = ["AVAILABLE", "LoadBudget", "probe_load", "guarded", "LAST_FAULT"]

# ---------------------------------------------------------------------------
# A guardian process for supervision

#: The last fault :func:`guarded` reported in this process (None: none):
#: ``{"files": [...], "why": str, "doing": "run"|"load"|None}``.
LAST_FAULT: dict | None = None


def _close_runs(runs: dict, status: str, reason: str) -> None:
    """Close the journal runs a dead child left open (status ``status``)."""
    # Imported only when a child died with runs open; the journal imports
    # engine.guardian, not this module, so this makes no cycle.
    from engine.journal import Journal

    by_path: dict[str, list[int]] = {}
    for path, run in runs:
        by_path.setdefault(path, []).append(run)
    for path, ids in by_path.items():
        try:
            with Journal(path) as journal:
                for run in ids:
                    journal.finish_run(run, status, reason=reason)
        except Exception as exc:  # noqa: BLE001 - the fault is reported anyway
            print(f"{path}: [JN105] could not close the interrupted run(s) {ids} in the journal: {exc}",
                  file=sys.stderr)


def _die_with(parent: int) -> None:  # pragma: no cover - runs in the forked child
    """Have the kernel kill this process when ``parent`` ends (Linux): a guardian
    killed outright must not leave its supervising child behind."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # it ended before the request took effect
        os._exit(1)


def _be_the_child(fn, write: int, parent: int, memory_mib: int, report) -> None:  # pragma: no cover
    """The forked child of :func:`guarded`: run ``fn`` with the notes going to
    the guardian, under the memory limit, and exit with its status."""
    _die_with(parent)
    guardian.WATCH_FD = write
    base = _vm_bytes()
    if base and memory_mib:
        try:
            _limit_memory(base + memory_mib * 2**20)
        except (ValueError, OSError):
            pass
    code = 1
    try:
        try:
            code = int(fn() or 0)
        except (BudgetError, RuleError) as exc:
            # a fault of the knowledge base, like a crash: the guardian reports it
            # and falls back on the last good rules
            kind = "budget" if isinstance(exc, BudgetError) else "error"
            guardian.note("B " + json.dumps([exc.file, exc.rule, str(exc), kind]))
            code = 1
        except BaseException as exc:  # noqa: BLE001 - the child reports and exits here
            try:
                code = report(exc) if report is not None else 1
            except BaseException:  # noqa: BLE001 - not the user's error: show it
                import traceback

                traceback.print_exc()
                code = 1
        sys.stdout.flush()
        sys.stderr.flush()
        guardian.note(f"X {code}")
    finally:
        os._exit(code)


class _Watcher:
    """What the guardian knows of its child, from the child's notes."""

    def __init__(self, run_seconds: float, load_seconds: float):
        self.run_seconds, self.load_seconds = run_seconds, load_seconds
        self.files: list[str] = []
        self.runs: dict[tuple[str, int], bool] = {}   # journal runs the child opened and has not closed
        self.doing_now: str | None = None
        self.started: float | None = None
        self.budget, self.doing = run_seconds, "run"
        self.finished: int | None = None
        self.over_budget: list | None = None  # [file, rule, message, kind] of a run stopped by a budget or error
        self.last_closed: tuple[str, int] | None = None  # the journal run the child closed last
        self.stopped_run: tuple[str, int] | None = None  # the one it closed before its budget note

    def wait(self) -> float | None:
        """Seconds the child has left in what it is timed for (None: not timed)."""
        return None if self.started is None else max(0.0, self.started + self.budget - time.monotonic())

    def feed(self, line: bytes) -> None:
        """Take one note (see :mod:`engine.guardian`)."""
        if line == b"R":
            self.started, self.budget, self.doing = time.monotonic(), self.run_seconds, "run"
            self.doing_now = "run"
        elif line == b"L":
            self.started, self.budget, self.doing = time.monotonic(), self.load_seconds, "load"
            self.doing_now = "load"
        elif line in (b"E", b"M"):
            self.started = self.doing_now = None
        elif line.startswith(b"J "):
            try:
                path, run, opened = json.loads(line[2:].decode(errors="replace"))
                key = (str(path), int(run))
            except (ValueError, TypeError):
                return
            if opened:
                self.runs[key] = True
            else:
                self.runs.pop(key, None)
                self.last_closed = key
        elif line.startswith(b"F "):
            try:
                got = json.loads(line[2:].decode(errors="replace"))
            except ValueError:
                return
            if isinstance(got, list):
                self.files = [str(f) for f in got if f]
        elif line.startswith(b"B "):
            try:
                got = json.loads(line[2:].decode(errors="replace"))
            except ValueError:
                return
            if isinstance(got, list) and len(got) in (3, 4):
                self.over_budget = [None if g is None else str(g) for g in got] + ["budget"] * (4 - len(got))
                self.stopped_run = self.last_closed  # the run the stopped rules were in, closed as aborted
        elif line.startswith(b"X ") and line[2:].lstrip(b"-").isdigit():
            self.finished = int(line[2:])


def _watch(read: int, pid: int, watcher: _Watcher) -> tuple[bool, int]:
    """Read the child's notes until it ends, or kill it when it runs past its
    budget; returns (timed out, wait status)."""
    buf = b""
    timed_out = False
    try:
        while True:
            try:
                ready, _, _ = select.select([read], [], [], watcher.wait())
            except KeyboardInterrupt:
                continue  # Ctrl-C reached the child too (one process group): it ends its run
            if not ready:
                timed_out = True
                os.kill(pid, signal.SIGKILL)
                break
            chunk = os.read(read, 65536)
            if not chunk:
                break
            buf += chunk
            *lines, buf = buf.split(b"\n")
            for line in lines:
                watcher.feed(line)
    finally:
        os.close(read)
        while True:
            try:
                _, status = os.waitpid(pid, 0)
                break
            except KeyboardInterrupt:
                continue
    return timed_out, status


def _report_fault(watcher: _Watcher, timed_out: bool, status: int, then: str,
                  during: str = "supervision") -> None:
    """Print the KB310 fault of a child that did not finish, note it in
    :data:`LAST_FAULT` and close the journal runs it left open."""
    global LAST_FAULT
    if watcher.over_budget is not None and not timed_out:
        why = (f"the rules went past a budget ({watcher.over_budget[2]})"
               if watcher.over_budget[3] == "budget" else
               f"CLIPS stopped a rule's actions on an error ({watcher.over_budget[2]})")
    elif timed_out:
        what = "a run of the rules" if watcher.doing == "run" else "a load of the rule files"
        why = f"{what} did not end within its time budget of {watcher.budget:g} s (the guardian stopped it)"
    elif os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        why = f"the rules crashed CLIPS with {_SIGNALS.get(sig, signal.Signals(sig).name)}"
    else:
        why = f"CLIPS ended the process (exit status {os.WEXITSTATUS(status)}; out of memory?)"
    # the knowledge base's own files (its rules and learned rules) are not blamed while others are in use
    shipped = builtin_rule_files()
    learned = (shipped[0].parents[1] / "learned").glob("*.clp") if shipped else ()
    builtin = {str(p) for p in shipped} | {str(p) for p in learned}
    own = [f for f in watcher.files if f not in builtin] or watcher.files
    # with no rule named (a crash, a hang, the conditions matched when the
    # engine asserted a fact), every file that may have run is named: none
    # is singled out on a guess
    where = ", ".join(own) if own else "<rules>"
    if watcher.over_budget is not None and watcher.over_budget[0]:
        # the file of the rule that was stopped; the knowledge base's own file is
        # not blamed while others are in use, though: past a budget the rule named
        # is only a witness (the one firing or next, whose actions other files'
        # rules may have slowed), and an error in a shipped rule's actions may be
        # another file's doing (its join test, run by the shipped rule's assert;
        # a value of its making)
        stopped = watcher.over_budget[0]
        others = [f for f in watcher.files if f not in builtin]
        if stopped in builtin and others:
            where, own = ", ".join(others), others
        else:
            where, own = stopped, [stopped]
    # names are shown escaped whole: a line feed in a file's name must not print a line of its own
    shown = escape_name(where)
    message = f"{why} during {during}: a fault of the knowledge base (rule files in use: " \
              f"{', '.join(escape_name(f) for f in own) or 'none'})"
    LAST_FAULT = {"files": own, "why": why, "doing": watcher.doing_now, "file": where}
    runs = dict(watcher.runs)
    if watcher.over_budget is not None and watcher.stopped_run is not None:
        runs.setdefault(watcher.stopped_run, True)  # a fault of the knowledge base, not an abort
    if runs:
        _close_runs(runs, "kb-fault", f"{shown}: [KB310] {message}")
    ended = "The cell stopped with the supervising process; " if during == "supervision" else \
        "The engine's process ended with it; "
    print(escape_controls(f"{shown}: [KB310] {message}. {ended}{then}."), file=sys.stderr)


def guarded(fn, *, run_seconds: float = 30.0, load_seconds: float = 60.0, memory_mib: int = 4096,
            report=None, then: str = "supervision stopped", during: str = "supervision") -> int:
    """Run ``fn()`` (a command's body; returns its exit status) in a forked child
    watched by this process, the guardian, which CLIPS's code never runs in.

    Should the child die by a signal (a segfault or SIGFPE in CLIPS), stop
    without finishing (CLIPS ends the process when it runs out of memory), or
    spend more than ``run_seconds`` in one run of the rules or ``load_seconds``
    in one load of rule files (the guardian kills it), have a run stopped by its
    firing budget (:class:`~engine.errors.BudgetError`), or use more than
    ``memory_mib`` MiB of memory above what it started with, the guardian prints a ``KB310`` knowledge-base fault naming the rule
    files the engine held and returns 1: the cell, simulated inside the child,
    stops with it, and supervision stops cleanly. ``report(exc)`` turns an
    exception of ``fn`` into an exit status in the child (printing it).
    ``during``: what the fault stopped, for its message (``"supervision"``:
    the cell stopped with it). Where there is no ``fork``, ``fn`` runs here.
    """
    global LAST_FAULT
    if not AVAILABLE:
        return fn()
    sys.stdout.flush()
    sys.stderr.flush()
    read, write = os.pipe()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(read)
        _be_the_child(fn, write, parent, memory_mib, report)
    os.close(write)
    LAST_FAULT = None
    watcher = _Watcher(run_seconds, load_seconds)
    timed_out, status = _watch(read, pid, watcher)
    if watcher.finished is not None and not timed_out and os.WIFEXITED(status) and watcher.over_budget is None:
        if watcher.runs:  # ended on an error with a run open (the child reported the error)
            _close_runs(watcher.runs, "interrupted", f"the supervising process ended (exit status "
                                                     f"{watcher.finished}) before the run did")
        return watcher.finished
    _report_fault(watcher, timed_out, status, then, during)
    return 1
