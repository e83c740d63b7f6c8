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
import ctypes
import os
import threading
import time

from .. import guardian
from kb.errors import Diagnostic

from ..errors import BudgetError, ClipsError, EngineError
from . import _capi
from ._capi import ffi, lib
from .messages import halted_rule

__all__ = ["RUN_SECONDS", "RUN_MEMORY_MIB", "POLL", "Watchdog", "WATCHDOG", "check_rest", "raise_halted", "matching",
           "loading", "load_fault", "STR_REPLACE_MAX", "guard_str_replace"]

_HALTED = "[PRCCODE4]"    # CLIPS's "Execution halted during the actions of defrule"

#: default wall-clock seconds one run of the rules may take (the guardian's run budget)
RUN_SECONDS = 30.0
#: default memory one run of the rules may add to what CLIPS holds, in MiB
RUN_MEMORY_MIB = 1024
#: seconds between two readings of a running environment's memory
POLL = 0.01


class _Armed:
    __slots__ = ("address", "deadline", "expired", "capture", "limit", "why", "loading", "budget", "reported")

    def __init__(self, address: int, deadline: float, capture, limit: int | None, loading: bool = False):
        self.address, self.deadline, self.expired, self.capture = address, deadline, False, capture
        self.limit = limit        # bytes CLIPS may hold before the run is halted (None: no limit)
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
        token = _Armed(address, deadline, capture, limit, loading)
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
                for token in list(self._armed):
                    if token.deadline <= now:
                        self._halt(token, "time")
                    elif token.limit is not None and _capi.mem_used(token.address) > token.limit:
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
    nxt = lib.GetNextActivation(env_ptr, ffi.NULL)
    if nxt == ffi.NULL:
        return
    rule = ffi.string(lib.ActivationRuleName(nxt)).decode()
    file = _file_of(rule, rules_by_file)
    raise BudgetError(
        f"the run was stopped after {n} rule firings, its budget: rule '{rule}' (of "
        f"{file or 'the rules typed in'}) was about to fire again, so the rules do not "
        f"come to rest", rule=rule, file=file)


def raise_halted(env, cap, callback_errors: list, seconds: float, rules_by_file: dict[str, list[str]],
                 why: str = "time", memory_mib: float | None = None) -> None:
    """BudgetError for a run the watchdog halted at its time or memory budget (``why``): CLIPS's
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
             memory_mib: float | None = None):
    """The time and memory budgets around a call from Python that makes CLIPS
    match facts against the rules' conditions (an assert, a retract, a modify,
    a reset): a ``test`` CE that never ends runs there, outside any run, and a
    reset evaluates the deffacts. The watchdog halts it as it does a run
    (BudgetError), and the guardian times it as a run."""
    token = WATCHDOG.arm(env._env, seconds, cap, memory_mib)
    guardian.run_started()
    try:
        yield
    finally:
        guardian.run_ended()
        halted = WATCHDOG.disarm(token)
    if halted:
        raise_halted(env, cap, callback_errors, seconds, rules_by_file,
                     "matching" if token.why == "time" else "matching-memory", memory_mib)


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


# -- one call that makes a great deal at once -------------------------------------

#: the longest string one ``str-replace`` or ``implode$`` may make, in bytes
#: (64 MiB): one call of str-replace multiplies its string's length by the
#: replacement's (a 32 KB string by a 128 KB one is 4 GB), one of implode$ the
#: length of a string by the times a multifield holds it (a few KB of
#: multifield can hold a 1 MiB string 4096 times), inside CLIPS, before the
#: watchdog can look
STR_REPLACE_MAX = 1 << 26

_LEXEMES = 0x4 | 0x8 | 0x100          # SYMBOL_BIT | STRING_BIT | INSTANCE_NAME_BIT
_MAKE = {2: lib.CreateSymbol, 3: lib.CreateString, 8: lib.CreateInstanceName}   # by CLIPS's type


def _refuse(env, result, why: str) -> None:
    """Stop the call: CLIPS's evaluation error (it stops the rule's actions),
    ``why`` on stderr, an empty string as the value."""
    lib.WriteString(ffi.cast("Environment *", env), b"stderr",
                    f"[CELLSUP2] {why}, over the {STR_REPLACE_MAX} one call may make\n".encode())
    _capi._set_evaluation_error(env, True)
    result.lexemeValue = lib.CreateString(ffi.cast("Environment *", env), b"")


def _str_replace(env, context, out) -> None:
    """CLIPS's ``str-replace``, each argument evaluated once (a check and a
    second evaluation could see two values), refused with an evaluation
    error (CLIPS stops the rule's actions) when its result would be longer
    than :data:`STR_REPLACE_MAX`."""
    env_ptr, ctx = ffi.cast("Environment *", env), ffi.cast("UDFContext *", context)
    args = [ffi.new("UDFValue *") for _ in range(3)]
    result = ffi.cast("UDFValue *", out)
    for n, value in enumerate(args, 1):
        if not lib.UDFNthArgument(ctx, n, _LEXEMES, value):
            result.lexemeValue = lib.CreateString(env_ptr, b"")
            return   # CLIPS reported the argument's type and set its error
    text, old, new = (ffi.string(v.lexemeValue.contents) for v in args)
    hits = text.count(old) if old else 0
    size = len(text) + hits * (len(new) - len(old))
    if size > STR_REPLACE_MAX:
        _refuse(env, result, f"str-replace refused: its result would be {size} bytes")
        return
    made = text.replace(old, new) if old else text
    result.lexemeValue = _MAKE.get(args[0].header.type, lib.CreateString)(env_ptr, made)


def _safe(fn):
    """``fn`` as CLIPS may call it: an exception (which ctypes would drop,
    leaving the result unset) becomes CLIPS's evaluation error and an empty string."""
    def call(env, context, out) -> None:
        try:
            fn(env, context, out)
        except Exception:  # noqa: BLE001 - nothing may leave a C callback
            _capi._set_evaluation_error(env, True)
            ffi.cast("UDFValue *", out).lexemeValue = lib.CreateString(ffi.cast("Environment *", env), b"")
    return call


_STR_REPLACE = _capi._UDF(_safe(_str_replace))
_implode = _capi._SO.ImplodeMultifield
_implode.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
_implode.restype = ctypes.c_void_p
_strlen = ctypes.CDLL(None).strlen
_strlen.argtypes = [ctypes.c_void_p]
_strlen.restype = ctypes.c_size_t


def _implode_size(value) -> int:
    """A bound on the length of ``(implode$ value)``, counted no further than
    past :data:`STR_REPLACE_MAX` (each string's length read once, however
    often the multifield holds it)."""
    fields = ffi.cast("CLIPSValue *", value.multifieldValue.contents)   # (declared [1] in C)
    lengths: dict[int, int] = {}
    size = 0
    for i in range(value.begin, value.begin + value.range):
        field = fields[i]
        kind = field.header.type
        if kind in (2, 3, 8):                 # symbol, string, instance name
            where = int(ffi.cast("uintptr_t", field.lexemeValue))
            if where not in lengths:
                lengths[where] = _strlen(int(ffi.cast("uintptr_t", field.lexemeValue.contents)))
            size += lengths[where] * (2 if kind == 3 else 1) + 3   # escapes, quotes or brackets, a space
        else:
            size += 64                         # a number or an address
        if size > STR_REPLACE_MAX:
            break
    return size


def _implode_guarded(env, context, out) -> None:
    """CLIPS's ``implode$``, its argument evaluated once, refused as
    :func:`_str_replace` is when its result would be too long."""
    env_ptr = ffi.cast("Environment *", env)
    value = ffi.new("UDFValue *")
    result = ffi.cast("UDFValue *", out)
    if not lib.UDFNthArgument(ffi.cast("UDFContext *", context), 1, 0x10, value):   # MULTIFIELD_BIT
        result.lexemeValue = lib.CreateString(env_ptr, b"")
        return
    size = _implode_size(value)
    if size > STR_REPLACE_MAX:
        _refuse(env, result, f"implode$ refused: its result would be over {STR_REPLACE_MAX} bytes")
        return
    result.lexemeValue = ffi.cast("CLIPSLexeme *", _implode(env, _capi.addr(value)))


_IMPLODE = _capi._UDF(_safe(_implode_guarded))
_CLIPS_IMPLODE = ctypes.cast(_capi._SO.ImplodeFunction, ctypes.c_void_p).value
_CLIPS_STR_REPLACE = ctypes.cast(_capi._SO.StrReplaceFunction, ctypes.c_void_p).value


def guard_str_replace(env) -> None:
    """Have ``str-replace`` and ``implode$`` in ``env`` (a clipspy environment)
    bounded by :data:`STR_REPLACE_MAX`; EngineError when their entries are not
    CLIPS's own as this build lays them out (see :func:`engine.clips._capi.guard_format`)."""
    for name, c_name, clips_own, mine in ((b"str-replace", b"StrReplaceFunction", _CLIPS_STR_REPLACE, _STR_REPLACE),
                                          (b"implode$", b"ImplodeFunction", _CLIPS_IMPLODE, _IMPLODE)):
        entry = _capi._find_function(_capi.addr(env._env), name)
        slots = ctypes.cast(entry, ctypes.POINTER(ctypes.c_void_p)) if entry else None
        ours = ctypes.cast(mine, ctypes.c_void_p).value
        if slots is None or ctypes.string_at(slots[1]) != c_name or slots[3] not in (clips_own, ours):
            raise EngineError(f"CLIPS's {name.decode()} function is not laid out as this clipspy build's should "
                              f"be; cellsup's engine supports clipspy {_capi.SUPPORTED} (CLIPS "
                              f"{_capi.SUPPORTED_CLIPS}) only")
        slots[3] = ours
