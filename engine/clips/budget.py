"""The budgets of one :meth:`Engine.run`: rule firings, and wall-clock seconds.

A run that never comes to rest (rules that fire each other for ever) is
stopped by the firing budget. A single action that never ends, such as
``(while TRUE)``, fires no more rules, so a watchdog thread sets CLIPS's
halt-execution flag once the run's time budget is over: CLIPS stops the
action at its next loop turn or action, and the run ends with a
:class:`~engine.errors.BudgetError` that names the rule that was firing.

One watchdog thread serves every engine of the process. Arming it for a run
costs two lock round trips; the thread wakes at most once per budget period.
"""
from __future__ import annotations

import os
import threading
import time

from ..errors import BudgetError
from . import _capi
from ._capi import ffi, lib
from .messages import halted_rule

__all__ = ["RUN_SECONDS", "Watchdog", "WATCHDOG", "check_rest", "raise_halted"]

_HALTED = "[PRCCODE4]"    # CLIPS's "Execution halted during the actions of defrule"

#: default wall-clock seconds one run of the rules may take (the guardian's run budget)
RUN_SECONDS = 30.0


class _Armed:
    __slots__ = ("address", "deadline", "expired", "capture")

    def __init__(self, address: int, deadline: float, capture):
        self.address, self.deadline, self.expired, self.capture = address, deadline, False, capture


class Watchdog:
    """Halts a CLIPS environment whose run is past its deadline."""

    def __init__(self):
        self._cv = threading.Condition()
        self._armed: set[_Armed] = set()
        self._wake: float | None = None   # when the thread will look next (None: idle)
        self._thread: threading.Thread | None = None

    def arm(self, env_ptr, seconds: float | None, capture=None) -> _Armed:
        """Start watching a run of the environment ``env_ptr``; returns its token
        (``seconds`` None: a token that never expires, nothing is watched).
        ``capture``: the environment's output capture, made quiet at the halt (CLIPS's
        warning about it becomes the BudgetError, not a log line)."""
        token = _Armed(_capi.addr(env_ptr), time.monotonic() + (seconds or 0.0), capture)
        if seconds is None:
            return token
        with self._cv:
            self._armed.add(token)
            if self._thread is None:
                self._thread = threading.Thread(target=self._watch, name="cellsup-run-watchdog", daemon=True)
                self._thread.start()
            elif self._wake is None or self._wake > token.deadline:
                self._cv.notify()
        return token

    def disarm(self, token: _Armed) -> bool:
        """Stop watching; True when the run was halted (the flag is cleared again)."""
        with self._cv:
            self._armed.discard(token)
        if token.expired:
            _capi.set_halt_execution(token.address, False)
        return token.expired

    def _watch(self) -> None:
        with self._cv:
            while True:
                now = time.monotonic()
                for token in [t for t in self._armed if t.deadline <= now]:
                    token.expired = True
                    self._armed.discard(token)
                    if token.capture is not None:
                        token.capture.quiet = True
                    _capi.set_halt_execution(token.address, True)
                self._wake = min((t.deadline for t in self._armed), default=None)
                self._cv.wait(None if self._wake is None else self._wake - now)


#: the process's watchdog
WATCHDOG = Watchdog()
# a forked child has no watchdog thread: it starts its own at its first run
os.register_at_fork(after_in_child=lambda: WATCHDOG.__init__())


def _file_of(rule: str | None, rules_by_file: dict[str, list[str]]) -> str | None:
    return next((f for f, names in rules_by_file.items() if rule in names), None)


def check_rest(env_ptr, n: int, rules_by_file: dict[str, list[str]]) -> None:
    """BudgetError when an activation is still waiting after ``n`` firings, the budget."""
    nxt = lib.GetNextActivation(env_ptr, ffi.NULL)
    if nxt == ffi.NULL:
        return
    rule = ffi.string(lib.ActivationRuleName(nxt)).decode()
    file = _file_of(rule, rules_by_file)
    raise BudgetError(
        f"the run was stopped after {n} rule firings, its budget: rule '{rule}' (of "
        f"{file or 'the rules typed in'}) was about to fire again, so the rules do not "
        f"come to rest", rule=rule, file=file)


def raise_halted(env, cap, callback_errors: list, seconds: float, rules_by_file: dict[str, list[str]]) -> None:
    """BudgetError for a run the watchdog halted at its time budget: CLIPS's
    warning (on ``stdwrn``, in the captured output) names the rule whose actions
    were halted; that warning, the error text, the callback errors and the error
    state are cleared."""
    halts = [line for line in cap.lines if _HALTED in line]
    rule = halted_rule(halts[-1] + "\n") if halts else None
    if rule is None:  # halted between two firings: the one about to fire
        nxt = lib.GetNextActivation(env._env, ffi.NULL)
        rule = None if nxt == ffi.NULL else ffi.string(lib.ActivationRuleName(nxt)).decode()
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
    raise BudgetError(f"the run was stopped after {seconds:g} s, its time budget: {where}, "
                       f"so it does not end", rule=rule, file=file)
