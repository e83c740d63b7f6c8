"""Disposable child processes for CLIPS work that may crash, hang or exhaust memory:
trial loads in a confined child, and the guardian of ``cellsup run``.

A segfault or SIGFPE in CLIPS's C code cannot be caught inside the process
that runs it, a ``(while TRUE)`` in a defglobal value never gives control
back, and a deffacts of many facts against a rule of many patterns can fill
the memory without one function call. So before the engine loads checked
text into its own process it loads the same text, construct by construct,
and resets it (which asserts the deffacts) in a forked child under budgets:
a wall-clock time limit, a memory limit (``RLIMIT_AS``) and a CPU limit. The
child defines the engine's Python functions as stand-ins that do nothing, and
never touches the parent's state: what it does is lost when it exits.

The child is confined as well as the platform allows (see :func:`_confine`):
it cannot write a file or start a process, and run as root it sees an empty
folder as its whole file system and runs as nobody.

A child that dies by a signal, runs past its time or its memory, or stops
for any other reason is a knowledge-base fault (``KB310``) naming the file it
was loading (or the reset of the whole set), and the engine loads nothing.

Where the platform has no ``fork`` the probe is skipped (:data:`AVAILABLE`).

>>> probe_load([("ok.clp", ["(deffacts d (a))"])], seconds=10, memory_mib=256)
"""
from __future__ import annotations

import json
import os
import resource
import select
import signal
import sys
import tempfile
import time
from dataclasses import dataclass

from kb.errors import Diagnostic, escape_controls

from .. import guardian
from ..errors import BudgetError, RuleError
from .loading import builtin_rule_files
from .messages import guard_format

__all__ = ["AVAILABLE", "LoadBudget", "probe_load", "guarded", "LAST_FAULT"]

AVAILABLE = hasattr(os, "fork")

_SIGNALS = {signal.SIGSEGV: "a segmentation fault", signal.SIGFPE: "an arithmetic fault (SIGFPE)",
            signal.SIGBUS: "a bus error", signal.SIGABRT: "an abort", signal.SIGILL: "an illegal instruction",
            signal.SIGXCPU: "its CPU time budget"}


@dataclass(frozen=True)
class LoadBudget:
    """What one load (and the reset after it) may take: wall-clock seconds and
    memory above what the process already uses, in MiB."""

    seconds: float = 20.0
    memory_mib: int = 1024


def _vm_bytes() -> int:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return 0


def _confine(jail: str) -> None:  # pragma: no cover - runs in the forked child
    """Take from the child what it could touch: no file may grow (``RLIMIT_FSIZE``
    0, SIGXFSZ ignored so a write fails), no process may start (``RLIMIT_NPROC``
    0); run as root, the child also moves into an empty folder as its root
    (``chroot``) and drops to user and group 65534 (nobody)."""
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))
    if os.geteuid() == 0:
        os.chroot(jail)
        os.chdir("/")
        os.setgroups([])
        os.setgid(65534)
        os.setuid(65534)
    resource.setrlimit(resource.RLIMIT_NPROC, (0, 0))


def _limit_memory(limit: int) -> None:
    """Cap this process's address space at ``limit`` bytes (never above a cap it
    already has: an unprivileged process cannot raise its hard limit)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    if soft != resource.RLIM_INFINITY:
        limit = min(limit, soft)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _child(pieces: list[tuple[str, list[str]]], functions: list[str], seconds: float, memory: int,
           report: int, jail: str, populate=None, per_file: bool = False,
           trace: bool = False) -> None:  # pragma: no cover - runs in the forked child
    code = 4
    try:
        import faulthandler

        faulthandler.disable()  # a crash here is the expected outcome, reported by the parent
        quiet = os.open(os.devnull, os.O_WRONLY)
        os.dup2(quiet, 1)  # CLIPS's own messages (out of memory...) are the engine load's to give
        os.dup2(quiet, 2)
        # Nothing to read: the terminal's input is the command's (a piped kb shell
        # session), and the engine's own load reads none either.
        os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.alarm(max(1, int(seconds) + 1))
        cpu = max(1, int(seconds) + 1)
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu))
        base = _vm_bytes()
        if base:
            _limit_memory(base + memory)
        import clips

        env = clips.Environment()
        guard_format(env)  # as the engine's environments
        for name in functions:
            def stand_in(*_args):
                return clips.Symbol("nil")
            stand_in.__name__ = name
            env.define_function(stand_in, name)
        if trace:
            _trace_calls(env, report)
        _confine(jail)
        failed = False
        last = len(pieces) - 1
        for number, (_, texts) in enumerate(pieces):
            os.write(report, f"{number}\n".encode())
            env.current_module = env.find_module("MAIN")  # as the engine's load: each file starts in MAIN
            for text in texts:
                try:
                    env.build(text)
                except clips.CLIPSError:
                    failed = True  # the engine's own load reports it, after loading the rest as here
            if failed:  # the engine never resets rules whose load failed
                continue
            if (per_file and populate is not None) or number == last:
                # per_file: after each file, to name the file whose rules met the
                # facts the engine asserts after its reset (a second trial, made
                # only to blame a fault of the first, which resets as the engine does)
                os.write(report, f"reset {number}\n".encode())
                env.reset()
                if populate is not None:
                    try:
                        populate(env)
                    except (MemoryError, RecursionError):
                        raise
                    except Exception:  # noqa: BLE001 - templates not all loaded yet: the engine reports
                        if number == last:
                            failed = True
        os.write(report, b"done\n")
        code = 0
    except MemoryError:
        code = 3
    except BaseException:  # noqa: BLE001 - whatever it was, the child must exit here
        code = 4
    finally:
        os._exit(code)


def _trace_calls(env, report: int) -> None:  # pragma: no cover - runs in the forked child
    """Have CLIPS tell, on the ``report`` pipe, each call of a deffunction or
    generic function (its ``watch`` trace): the last one before a fault names
    the function that was running."""
    import clips

    class Trace(clips.Router):  # CLIPS writes "DFN ", ">> ", the name, ... one token a call
        want = 0

        def query(self, name):
            return name == "stdout"

        def write(self, name, message):
            if message in ("DFN ", "GNC ", "MTH "):
                self.want = 1
            elif message == ">> " and self.want == 1:
                self.want = 2
            else:
                if self.want == 2:
                    os.write(report, f"call {message.strip()}\n".encode(errors="replace"))
                self.want = 0

    env.add_router(Trace("cellsup-trace", 60))
    for item in ("deffunctions", "generic-functions"):
        env.eval(f"(watch {item})")


def _running_file(lines: list[str], pieces: list[tuple[str, list[str]]]) -> tuple[str, str] | None:
    """The file defining the function the trace of a trial child named last, and its name."""
    from kb.clp import ClpSyntaxError, scan_definitions

    calls = [ln[5:] for ln in lines if ln.startswith("call ") and ln[5:]]
    if not calls:
        return None
    name = calls[-1].split("::")[-1]
    for path, texts in pieces:
        try:
            if name in scan_definitions("\n".join(texts)).functions:
                return path, name
        except ClpSyntaxError:
            continue
    return None


def probe_load(pieces: list[tuple[str, list[str]]], *, functions: tuple[str, ...] = (),
               seconds: float = 20.0, memory_mib: int = 1024, populate=None) -> Diagnostic | None:
    """Load ``pieces`` (``(path, [construct text, ...])`` per file) and reset, in a
    child; None when that ended well, else the ``KB310`` diagnostic of the fault.

    The child does what the engine's load does, in the same order: each file
    from module MAIN, every file loaded even after one CLIPS refused, one reset
    after the last file (none after a refusal), then ``populate(env)``, when
    given, which asserts the facts the engine asserts after its reset (the KB's
    taxonomy and causal links, the carried world facts). When that one reset
    faults, a second child resets and populates after each file, only to name
    the file whose rules met those facts (loaded into a network that holds them
    already, a file can fault while it loads); if the second does not fault, the
    fault of the first stands, named on the last file."""
    if not AVAILABLE or not pieces:
        return None
    lines, status, timed_out = _trial(pieces, functions, seconds, memory_mib, populate, per_file=False)
    if lines and lines[-1] == "done" and os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0:
        return None
    stage = lines[-1] if lines else "0"
    if stage.startswith("reset ") and populate is not None and len(pieces) > 1:
        again, again_status, again_timed_out = _trial(pieces, functions, seconds, memory_mib, populate,
                                                      per_file=True)
        if again and not (again[-1] == "done" and os.WIFEXITED(again_status)
                          and os.WEXITSTATUS(again_status) == 0):
            lines, status, timed_out, stage = again, again_status, again_timed_out, again[-1]
    if stage.startswith("reset "):
        number = int(stage.split()[1])
        facts = " and the knowledge base's own facts" if populate is not None else ""
        path, doing = pieces[number][0], f"the reset after loading this file and those before it (their " \
                                         f"deffacts and definstances{facts}, and the rules they match)"
        # the file of the function that was running, told by a third child that traces the calls
        traced, _, _ = _trial(pieces, functions, seconds, memory_mib, populate, per_file=False, trace=True)
        running = _running_file(traced, pieces)
        if running is not None:
            path = running[0]
            doing = (f"the reset after loading the files (their deffacts and definstances{facts}, and the "
                     f"rules they match), in function '{running[1]}' of this file,")
    else:
        path = pieces[int(stage) if stage.isdigit() else 0][0]
        doing = "loading this file into CLIPS"
    if timed_out or (os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGALRM, signal.SIGKILL)):
        why = f"did not end within its time budget of {seconds:g} s"
    elif os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        why = f"crashed CLIPS with {_SIGNALS.get(sig, signal.Signals(sig).name)}"
        if sig == signal.SIGXCPU:
            why = f"ran past its CPU time budget of {seconds:g} s"
    elif os.WEXITSTATUS(status) in (1, 3):
        why = f"ran out of its memory budget of {memory_mib} MiB"
    else:
        why = f"stopped CLIPS (exit status {os.WEXITSTATUS(status)})"
    return Diagnostic(str(path), None, "KB310",
                      f"{doing} {why} (tried in a separate process first); nothing was loaded")


def _trial(pieces, functions, seconds: float, memory_mib: int, populate,
           per_file: bool, trace: bool = False) -> tuple[list[str], int, bool]:
    """One trial child: the stages it reported, its wait status, whether it timed out."""
    jail = tempfile.mkdtemp(prefix="cellsup-probe-")
    os.chmod(jail, 0o555)
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(read)
        _child(pieces, list(functions), seconds, memory_mib * 2**20, write, jail, populate, per_file, trace)
    os.close(write)
    said = b""
    deadline = time.monotonic() + seconds
    timed_out = False
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                timed_out = True
                break
            ready, _, _ = select.select([read], [], [], left)
            if not ready:
                continue
            chunk = os.read(read, 4096)
            if not chunk:
                break
            said += chunk
    finally:
        os.close(read)
        if timed_out:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        _, status = os.waitpid(pid, 0)
        os.chmod(jail, 0o700)
        os.rmdir(jail)
    return said.decode(errors="replace").splitlines(), status, timed_out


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


def _report_fault(watcher: _Watcher, timed_out: bool, status: int, then: str) -> None:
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
    builtin = {str(p) for p in builtin_rule_files()}
    own = [f for f in watcher.files if f not in builtin] or watcher.files
    where = own[-1] if own else "<rules>"
    if watcher.over_budget is not None and watcher.over_budget[0]:
        where = watcher.over_budget[0]  # the file of the rule that was stopped
        own = [where]
    message = f"{why} during supervision: a fault of the knowledge base (rule files in use: " \
              f"{', '.join(own) or 'none'})"
    LAST_FAULT = {"files": own, "why": why, "doing": watcher.doing_now, "file": where}
    runs = dict(watcher.runs)
    if watcher.over_budget is not None and watcher.stopped_run is not None:
        runs.setdefault(watcher.stopped_run, True)  # a fault of the knowledge base, not an abort
    if runs:
        _close_runs(runs, "kb-fault", f"{where}: [KB310] {message}")
    print(escape_controls(f"{where}: [KB310] {message}. The cell stopped with the supervising process; {then}."),
          file=sys.stderr)


def guarded(fn, *, run_seconds: float = 30.0, load_seconds: float = 60.0, memory_mib: int = 4096,
            report=None, then: str = "supervision stopped") -> int:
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
    exception of ``fn`` into an exit status in the child (printing it). Where
    there is no ``fork``, ``fn`` runs here.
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
    _report_fault(watcher, timed_out, status, then)
    return 1
