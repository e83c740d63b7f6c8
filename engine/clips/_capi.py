"""The one door to clipspy's private C layer (``clips._clips``) and to CLIPS
functions clipspy does not wrap.

The engine reads facts straight from CLIPS's C structs, builds function calls
without parsing text and points CLIPS's output at C string builders while it
records firings (see :mod:`engine.clips.recorder`): clipspy's public API offers
none of that at the speed a supervised run needs. Those calls depend on the
clipspy build, so this module alone imports ``clips._clips`` and loads its
shared object with ``ctypes``, and it refuses, at import, a clipspy other
than the one it was written for (:data:`SUPPORTED`), with an
:class:`~engine.errors.EngineError` that names the supported version.
"""
from __future__ import annotations

import ctypes
from importlib import metadata

from engine.errors import EngineError

#: the clipspy release (and, in brackets, the CLIPS it embeds) this module is written for
SUPPORTED = "1.0.6"
SUPPORTED_CLIPS = "6.4.2"


def _installed_version() -> str | None:
    try:
        return metadata.version("clipspy")
    except metadata.PackageNotFoundError:
        import clips

        return getattr(clips, "__version__", None)


def check_version(found: str | None) -> None:
    """Raise EngineError unless ``found`` is the supported clipspy version.

    >>> check_version("1.0.6")
    >>> check_version("1.1.0")
    Traceback (most recent call last):
    ...
    engine.errors.EngineError: clipspy 1.1.0 is installed; cellsup's engine supports clipspy 1.0.6 (CLIPS 6.4.2) only: install it with pip install clipspy==1.0.6
    """
    if found is None or found.split("+")[0] != SUPPORTED:
        raise EngineError(f"clipspy {found or '(version unknown)'} is installed; cellsup's engine supports "
                          f"clipspy {SUPPORTED} (CLIPS {SUPPORTED_CLIPS}) only: install it with "
                          f"pip install clipspy=={SUPPORTED}")


check_version(_installed_version())

import clips._clips  # noqa: E402 - only once the version is known to fit

ffi, lib = clips._clips.ffi, clips._clips.lib  # for the modules of engine/clips

__all__ = ["ffi", "lib", "SUPPORTED", "check_version", "addr", "STRING_BUILDERS", "open_string_builder",
           "close_string_builder", "RULE_FIRES", "FACT_CHANGES", "CALLBACKS", "add_hook", "remove_hook",
           "set_halt_rules",
           "call_function", "HALT_EXECUTION", "set_halt_execution", "halt_execution", "mem_used",
           "guard_format"]

_SO = ctypes.CDLL(clips._clips.__file__)


def addr(ptr) -> int:
    """A cffi pointer as the integer address ctypes takes."""
    return int(ffi.cast("uintptr_t", ptr))


# String-builder destinations (OpenStringBuilderDestination): CLIPS writes a
# logical name's output into a C string builder, without a router callback.
try:
    _open_sb = _SO.OpenStringBuilderDestination
    _close_sb = _SO.CloseStringBuilderDestination
except AttributeError:  # a clipspy build that does not export them
    _open_sb = _close_sb = None
else:
    _open_sb.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p]
    _open_sb.restype = ctypes.c_bool
    _close_sb.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    _close_sb.restype = ctypes.c_bool

#: True when this clipspy build exports the string-builder destination functions
STRING_BUILDERS = _open_sb is not None


def open_string_builder(env_ptr, name: bytes, builder) -> bool:
    """Send logical name ``name`` of the environment into C string ``builder``."""
    return _open_sb(addr(env_ptr), name, addr(builder))


def close_string_builder(env_ptr, name: bytes) -> bool:
    return _close_sb(addr(env_ptr), name)


# CLIPS's own callbacks, which the firing recorder takes its records from: the
# functions added with Add{Before,After}RuleFiresFunction run right before a
# rule's actions (with its activation) and right after them, inside Run; those
# added with Add{Assert,Retract}Function run for every fact CLIPS asserts (once
# it is in the fact list) and retracts (before it leaves it), a modify being a
# retraction and an assertion of the same index. The callbacks are cffi
# callbacks (faster than ctypes ones); these functions take their addresses.
RULE_FIRES = "void(Environment *, Activation *, void *)"
FACT_CHANGES = "void(Environment *, void *, void *)"
_HOOKS = {}
for _kind in ("AfterRuleFires", "BeforeRuleFires", "Assert", "Retract"):
    try:
        _add, _remove = getattr(_SO, f"Add{_kind}Function"), getattr(_SO, f"Remove{_kind}Function")
    except AttributeError:  # pragma: no cover - every clipspy 1.0.6 build has them
        continue
    _add.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p]
    _add.restype = ctypes.c_bool
    _remove.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    _remove.restype = ctypes.c_bool
    _HOOKS[_kind] = (_add, _remove)

#: True when this clipspy build exports the rule-firing and fact callbacks firing records need
CALLBACKS = len(_HOOKS) == 4


def add_hook(env_ptr, kind: str, name: bytes, callback) -> bool:
    """Have CLIPS call the cffi ``callback`` (of type :data:`RULE_FIRES` for
    kinds ``"BeforeRuleFires"``/``"AfterRuleFires"``, :data:`FACT_CHANGES` for
    ``"Assert"``/``"Retract"``) under ``name``; False when it cannot. The caller
    keeps ``callback`` alive for as long as it is added."""
    hook = _HOOKS.get(kind)
    return hook is not None and bool(hook[0](addr(env_ptr), name, addr(callback), 0, None))


def remove_hook(env_ptr, kind: str, name: bytes) -> None:
    _HOOKS[kind][1](addr(env_ptr), name)


# SetHaltRules: what (halt) does, from Python: Run stops after the current firing.
_set_halt_rules = _SO.SetHaltRules
_set_halt_rules.argtypes = [ctypes.c_void_p, ctypes.c_bool]
_set_halt_rules.restype = None


def set_halt_rules(env_ptr, on: bool) -> None:
    """Have the running ``Run`` of the environment stop after the current firing."""
    _set_halt_rules(addr(env_ptr), on)


def call_function(env_ptr, name: bytes, *symbols: bytes) -> None:
    """Call CLIPS function ``name`` with symbol arguments, through a function
    call builder: no text is parsed (~1-2 us)."""
    fcb = lib.CreateFunctionCallBuilder(env_ptr, len(symbols))
    try:
        arg = ffi.new("CLIPSValue *")
        for sym in symbols:
            arg.value = lib.CreateSymbol(env_ptr, sym)
            lib.FCBAppend(fcb, arg)
        lib.FCBCall(fcb, name, ffi.new("CLIPSValue *"))
    finally:
        lib.FCBDispose(fcb)


# SetHaltExecution: clipspy's cffi layer does not declare it. CLIPS checks the
# flag between the actions of a rule and in every loop (while, loop-for-count,
# progn$...), so setting it from another thread stops a run that never ends;
# cffi lets go of the GIL while CLIPS runs, so that thread gets to run.
try:
    _set_halt = _SO.SetHaltExecution
    _get_halt = _SO.GetHaltExecution
except AttributeError:  # pragma: no cover - every clipspy 1.0.6 build has it
    _set_halt = _get_halt = None
else:
    _set_halt.argtypes = [ctypes.c_void_p, ctypes.c_bool]
    _set_halt.restype = None
    _get_halt.argtypes = [ctypes.c_void_p]
    _get_halt.restype = ctypes.c_bool

#: True when this clipspy build exports SetHaltExecution (the run time budget needs it)
HALT_EXECUTION = _set_halt is not None


def set_halt_execution(env_address: int, on: bool) -> None:
    """Set (or clear) CLIPS's halt-execution flag of the environment at ``env_address``
    (an :func:`addr`): safe from any thread."""
    _set_halt(env_address, on)


def halt_execution(env_address: int) -> bool:
    """CLIPS's halt-execution flag: set by CLIPS itself when an error stops the
    actions of a rule (or by :func:`set_halt_execution`). What a rule prints to
    ``stderr`` does not set it, so it tells CLIPS's own errors from text that
    only looks like them."""
    return bool(_get_halt(env_address))


# MemUsed: the bytes CLIPS's own allocator holds for an environment (what
# (mem-used) gives); a plain counter, read from the watchdog thread too.
_mem_used = _SO.MemUsed
_mem_used.argtypes = [ctypes.c_void_p]
_mem_used.restype = ctypes.c_longlong


def mem_used(env_address: int) -> int:
    """The bytes of memory CLIPS holds for the environment at ``env_address``."""
    return int(_mem_used(env_address))


# CLIPS's format, guarded. Its control string may come from a variable at run
# time, and CLIPS 6.4.2 formats each field into a fixed buffer (a width of 400
# corrupts its memory), so each environment's entry for ``format`` (a
# ``struct functionDefinition``: the C function is its fourth pointer, after
# the call name, the C name and the return types) is pointed at a checker
# that reads the control string (the call's second argument) and either
# refuses it (an evaluation error: CLIPS stops the rule's actions) or calls
# CLIPS's own FormatFunction. The layout is checked on each environment: the
# C name must be "FormatFunction" and the pointer CLIPS's own function.
_UDF = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p)
_find_function = _SO.FindFunction
_find_function.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
_find_function.restype = ctypes.c_void_p
_set_evaluation_error = _SO.SetEvaluationError
_set_evaluation_error.argtypes = [ctypes.c_void_p, ctypes.c_bool]
_set_evaluation_error.restype = None
_FORMAT = ctypes.cast(_SO.FormatFunction, ctypes.c_void_p).value
_format = _UDF(_FORMAT)
_LEXEME_BITS = 0x0C   # SYMBOL_BIT | STRING_BIT
_check_control = None  # control string -> what is wrong with it, or None


_CONTEXT_BYTES = 48   # struct udfContext: environment, context, theFunction, lastPosition, lastArg, returnValue


def _guarded(env, context, out) -> None:
    try:
        _check_then_format(env, context, out)
    except Exception:  # noqa: BLE001 - nothing may leave a C callback: refused, as CLIPS's error
        _set_evaluation_error(env, True)
        ffi.cast("UDFValue *", out).lexemeValue = lib.CreateString(ffi.cast("Environment *", env), b"")


def _check_then_format(env, context, out) -> None:
    value = ffi.new("UDFValue *")
    # reading the second argument moves the context's place in the argument
    # list, from which CLIPS's format goes on: it is put back as it was
    saved = ctypes.create_string_buffer(_CONTEXT_BYTES)
    ctypes.memmove(saved, context, _CONTEXT_BYTES)
    got = lib.UDFNthArgument(ffi.cast("UDFContext *", context), 2, _LEXEME_BITS, value)
    ctypes.memmove(context, saved, _CONTEXT_BYTES)
    if got:
        control = ffi.string(value.lexemeValue.contents).decode("utf-8", "replace")
        problem = _check_control(control)
        if problem is not None:
            lib.WriteString(ffi.cast("Environment *", env), b"stderr",
                            f"[CELLSUP1] format refused its control string: {problem}\n".encode())
            _set_evaluation_error(env, True)
            ffi.cast("UDFValue *", out).lexemeValue = lib.CreateString(ffi.cast("Environment *", env), b"")
            return
    _format(env, context, out)


_GUARDED = _UDF(_guarded)


def guard_format(env_ptr, check) -> None:
    """Have CLIPS's ``format`` in the environment ``env_ptr`` check its control
    string when it runs, with ``check(control) -> problem or None``; EngineError
    when the environment's ``format`` is not CLIPS's own as this module knows it."""
    global _check_control
    _check_control = check
    entry = _find_function(addr(env_ptr), b"format")
    slots = ctypes.cast(entry, ctypes.POINTER(ctypes.c_void_p)) if entry else None
    if slots is None or ctypes.string_at(slots[1]) != b"FormatFunction" or \
            slots[3] not in (_FORMAT, ctypes.cast(_GUARDED, ctypes.c_void_p).value):
        raise EngineError("CLIPS's format function is not laid out as this clipspy build's should be; "
                          f"cellsup's engine supports clipspy {SUPPORTED} (CLIPS {SUPPORTED_CLIPS}) only")
    slots[3] = ctypes.cast(_GUARDED, ctypes.c_void_p).value
