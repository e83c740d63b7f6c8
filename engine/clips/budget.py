"""The budgets of one :meth:`Engine.run`: rule firings, wall-clock seconds, memory.

A run that never comes to rest (rules that fire each other for ever) is
stopped by the firing budget. A single action that never ends, such as
``(while TRUE)``, fires no more rules, so a watchdog thread sets CLIPS's
halt-execution flag once the run's time budget is over: CLIPS stops the
action at its next loop turn or action, and the run ends with a
:class:`~engine.errors.BudgetError` that names the rule that was firing.
The same thread reads the memory CLIPS holds (``MemUsed``) every
:data:`POLL` seconds while a run with a memory budget goes on, and halts it
the same way once the run has taken more than its budget.

One watchdog thread serves every engine of the process. Arming it for a run
costs two lock round trips; the thread wakes at most once per budget period,
or every :data:`POLL` seconds while a run with a memory budget lasts.
"""
from __future__ import annotations

import contextlib
import os
import threading
import time

from .. import guardian
from kb.errors import Diagnostic

from ..errors import BudgetError, ClipsError
from . import _capi
from .blame import next_rule
from .messages import halted_rule

__all__ = ["RUN_SECONDS", "RUN_MEMORY_MIB", "POLL", "Watchdog", "WATCHDOG", "check_rest", "raise_halted", "matching",
           "loading", "load_fault"]

_HALTED = "[PRCCODE4]"    # CLIPS's "Execution halted during the actions of defrule"

#: default wall-clock seconds one run of the rules may take (the guardian's run budget)
RUN_SECONDS = 30.0
#: default memory one run of the rules may add to what CLIPS holds, in MiB
RUN_MEMORY_MIB = 1024
#: seconds between two readings of a running environment's memory
POLL = 0.01
#: the bytes under which a single call's result is not weighed against the memory budget
SMALL = 1 << 20


def _resident() -> int:
    """The bytes this process holds in memory now (0 where the system does not say)."""
    try:
        with open("/proc/self/statm", "rb") as f:
            return int(f.read().split()[1]) * _PAGE
    except (OSError, ValueError, IndexError):
        return 0


_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


class _Armed:
    __slots__ = ("address", "deadline", "expired", "capture", "limit", "resident", "why", "loading", "budget",
                 "reported")

    def __init__(self, address: int, deadline: float, capture, limit: int | None, loading: bool = False,
                 resident: int | None = None):
        self.address, self.deadline, self.expired, self.capture = address, deadline, False, capture
        self.limit = limit        # bytes CLIPS may hold before the run is halted (None: no limit)
        # bytes the process may hold before it is halted: what Python reads of CLIPS's
        # values (one string shared by many facts is a copy in each fact read) counts too
        self.resident = resident
        self.why = "time"         # what halted it: "time" or "memory"
        self.loading = loading    # a load: halted with CLIPS's evaluation error set as well
        self.budget: tuple = ()   # a load's (seconds, MiB), for its error
        self.reported = False     # a load's halt was raised as an error already


class Watchdog:
    """Halts a CLIPS environment whose run is past its deadline or its memory budget."""

    def __init__(self):
        self._cv = threading.Condition()
        self._armed: set[_Armed] = set()
        self._wake: float | None = None   # when the thread will look next (None: idle)
        self._thread: threading.Thread | None = None

    def arm(self, env_ptr, seconds: float | None, capture=None, memory_mib: float | None = None, *,
            loading: bool = False) -> _Armed:
        """Start watching a run of the environment ``env_ptr``; returns its token
        (``seconds`` and ``memory_mib`` None: a token that never expires, nothing
        is watched). ``memory_mib``: what the run may add to the memory CLIPS
        holds now. ``capture``: the environment's output capture, made quiet at
        the halt (CLIPS's warning about it becomes the BudgetError, not a log line).
        ``loading``: the token of a load, which the halt flag alone does not
        stop (CLIPS looks at it only in loops and between actions): the
        evaluation error is set too, and CLIPS refuses the construct whose
        value it was evaluating, and the rest of the file."""
        address = _capi.addr(env_ptr)
        limit = None if memory_mib is None else _capi.mem_used(address) + int(memory_mib * 2**20)
        deadline = time.monotonic() + (seconds if seconds is not None else 365 * 86400.0)
        # the process's own budget is set at the watchdog's first look (a short call never pays for it)
        token = _Armed(address, deadline, capture, limit, loading, None if memory_mib is None else -1)
        token.budget = (seconds, memory_mib)
        if seconds is None and limit is None:
            return token
        look = min(deadline, time.monotonic() + POLL) if limit is not None else deadline
        with self._cv:
            self._armed.add(token)
            if self._thread is None:
                self._thread = threading.Thread(target=self._watch, name="cellsup-run-watchdog", daemon=True)
                self._thread.start()
            elif self._wake is None or self._wake > look:
                self._cv.notify()
        return token

    def disarm(self, token: _Armed) -> bool:
        """Stop watching; True when the run was halted (the flag is cleared again)."""
        with self._cv:
            self._armed.discard(token)
        if token.expired:
            _capi.set_halt_execution(token.address, False)
        return token.expired

    def over(self, address: int, size: int) -> bool:
        """True when a call about to make ``size`` bytes in the environment at
        ``address`` would take its run past the memory budget: the run is
        halted then, as the watchdog would once the memory was taken (one call
        can take gigabytes before the watchdog looks). Results under
        :data:`SMALL` bytes are not looked at."""
        if size < SMALL or not self._armed:
            return False
        with self._cv:
            past = [t for t in self._armed if t.address == address and t.limit is not None
                    and _capi.mem_used(address) + size > t.limit]
            for token in past:
                self._halt(token, "memory")
        return bool(past)

    def _halt(self, token: _Armed, why: str) -> None:
        token.expired, token.why = True, why
        self._armed.discard(token)
        if token.capture is not None:
            token.capture.quiet = True
        _capi.set_halt_execution(token.address, True)
        if token.loading:
            _capi._set_evaluation_error(token.address, True)

    def _watch(self) -> None:
        with self._cv:
            while True:
                now = time.monotonic()
                held = _resident() if any(t.resident is not None for t in self._armed) else 0
                for token in list(self._armed):
                    if token.resident == -1 and held:
                        token.resident = held + int(token.budget[1] * 2**20)
                    if token.deadline <= now:
                        self._halt(token, "time")
                    elif token.limit is not None and (_capi.mem_used(token.address) > token.limit
                                                      or (token.resident not in (None, -1) and held > token.resident)):
                        self._halt(token, "memory")
                wake = min((t.deadline for t in self._armed), default=None)
                if any(t.limit is not None for t in self._armed):
                    wake = min(wake, now + POLL)
                self._wake = wake
                self._cv.wait(None if wake is None else max(0.0, wake - now))


#: the process's watchdog
WATCHDOG = Watchdog()
# a forked child has no watchdog thread: it starts its own at its first run
os.register_at_fork(after_in_child=lambda: WATCHDOG.__init__())


def _file_of(rule: str | None, rules_by_file: dict[str, list[str]]) -> str | None:
    return next((f for f, names in rules_by_file.items() if rule in names), None)


def check_rest(env_ptr, n: int, rules_by_file: dict[str, list[str]]) -> None:
    """BudgetError when an activation is still waiting after ``n`` firings, the budget."""
    rule = next_rule(env_ptr)
    if rule is None:
        return
    file = _file_of(rule, rules_by_file)
    raise BudgetError(
        f"the run was stopped after {n} rule firings, its budget: rule '{rule}' (of "
        f"{file or 'the rules typed in'}) was about to fire again, so the rules do not "
        f"come to rest", rule=rule, file=file)


def raise_halted(env, cap, callback_errors: list, seconds: float, rules_by_file: dict[str, list[str]],
                 why: str = "time", memory_mib: float | None = None, running=None,
                 call: str | None = None) -> None:
    """BudgetError for a run the watchdog halted at its time or memory budget (``why``):
    the rule is the one whose actions CLIPS halted (``running``, a
    :class:`~engine.clips.blame.Running`), else the one about to fire; CLIPS's
    warning (on ``stdwrn``, in the captured output), the error text, the
    callback errors and the error state are cleared. (Without ``running``
    the rule is read from CLIPS's warning, which a rule's output can imitate.)"""
    if running is not None:
        rule = running.stopped or next_rule(env._env)
    else:
        halts = [line for line in cap.lines if _HALTED in line]
        rule = (halted_rule(halts[-1] + "\n") if halts else None) or next_rule(env._env)
    kept = [line for line in cap.lines if _HALTED not in line]
    cap.lines.clear()
    cap.lines.extend(kept)
    cap.errors.clear()
    cap.quiet = False
    callback_errors.clear()
    env.clear_error_state()
    file = _file_of(rule, rules_by_file)
    where = (f"rule '{rule}' (of {file or 'the rules typed in'}) was firing"
             if rule else "no rule was named by CLIPS")
    if call is not None and why in ("matching", "matching-memory"):
        over = (f"after {seconds:g} s, its time budget: it does not end" if why == "matching" else
                f"when it had taken more than {memory_mib:g} MiB of memory, its memory budget")
        raise BudgetError(f"{call} was stopped {over}")
    if why == "matching":
        # CLIPS names no rule whose conditions it was matching: a rule named in
        # its messages fired earlier (and a warning naming a function could be
        # printed by a rule), so no file is named here, on a guess
        raise BudgetError(f"the engine's own call from Python that made CLIPS match facts (an assert, a "
                          f"retract, a reset) was stopped after {seconds:g} s, its time budget: the conditions "
                          f"of a rule do not end (CLIPS does not say which rule's)")
    if why == "matching-memory":
        raise BudgetError(f"a call from Python that made CLIPS match facts or evaluate them (an assert, a "
                          f"retract, a reset) was stopped when it had taken more than {memory_mib:g} MiB of "
                          f"memory, its memory budget")
    if why == "memory":
        raise BudgetError(f"the run was stopped when it had taken more than {memory_mib:g} MiB of memory, its "
                          f"memory budget: {where}", rule=rule, file=file)
    raise BudgetError(f"the run was stopped after {seconds:g} s, its time budget: {where}, "
                       f"so it does not end", rule=rule, file=file)


@contextlib.contextmanager
def matching(env, cap, callback_errors: list, seconds: float | None, rules_by_file: dict[str, list[str]],
             memory_mib: float | None = None, call: str | None = None):
    """The time and memory budgets around a call from Python that makes CLIPS
    match facts against the rules' conditions (an assert, a retract, a modify,
    a reset): a ``test`` CE that never ends runs there, outside any run, and a
    reset evaluates the deffacts. The watchdog halts it as it does a run
    (BudgetError), and the guardian times it as a run. ``call``: what the
    error names instead (an expression evaluated from Python)."""
    token = WATCHDOG.arm(env._env, seconds, cap, memory_mib)
    guardian.run_started()
    failed = None
    try:
        yield
    except Exception as exc:  # noqa: BLE001 - raised again below, unless the halt made it
        failed = exc
    finally:
        guardian.run_ended()
        halted = WATCHDOG.disarm(token)
    if halted:  # CLIPS's own error of the construct it was building, say, is the halt's doing
        raise_halted(env, cap, callback_errors, seconds, rules_by_file,
                     "matching" if token.why == "time" else "matching-memory", memory_mib, call=call)
    if failed is not None:
        raise failed


def load_fault(token: _Armed, path: str, what: str = "the load") -> ClipsError:
    """The KB310 error of a load (``what``: what was halted) that the watchdog
    halted at its time or memory budget, on ``path``; the token is marked reported."""
    seconds, memory_mib = token.budget
    token.reported = True
    over = (f"did not end within its time budget of {seconds:g} s" if token.why == "time" else
            f"took more than {memory_mib:g} MiB of memory, its memory budget")
    return ClipsError(diagnostics=[Diagnostic(path, None, "KB310", f"{what} of the rule files {over}; "
                                              "nothing was loaded")])


@contextlib.contextmanager
def loading(env, seconds: float | None, memory_mib: float | None, files: list):
    """The time and memory budgets of a load into ``env``, its reset and the
    facts asserted after it, in this process: the watchdog halts CLIPS there
    as it does a run, and CLIPS refuses what it was evaluating (see
    :meth:`Watchdog.arm`). Yields the token, for the load to stop on at once
    with :func:`load_fault` naming the file it was in; a halt after the load
    is a ClipsError (KB310) on the last of ``files``, raised at the end of the
    block over whatever error the halt caused there."""
    token = WATCHDOG.arm(env._env, seconds, None, memory_mib, loading=True)
    token.budget = (seconds, memory_mib)
    try:
        yield token
    finally:
        if WATCHDOG.disarm(token):
            env.clear_error_state()
            if not token.reported:
                raise load_fault(token, str(files[-1]) if files else "<kb>", "the reset after the load")
