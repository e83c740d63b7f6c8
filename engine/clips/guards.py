"""Bounds on one CLIPS call that makes a great deal at once.

The run's memory budget is watched between CLIPS's steps (:mod:`.budget`):
a single call that allocates gigabytes inside CLIPS's C code is over before
the watchdog can look, and when the memory runs out CLIPS ends the process
with no message. Here the calls that can multiply what the rules hold in
one go are given CLIPS's own behaviour with a bound on what they make:

- ``str-replace`` multiplies its string's length by the replacement's (a
  32 KB string by a 128 KB one is 4 GB);
- ``implode$`` repeats a string as often as a multifield holds it (a few KB
  of multifield can hold a 1 MiB string 4096 times);
- ``str-cat`` and ``sym-cat`` join as many arguments as are written (1024
  times a 1 MiB string is 1 GiB, copied twice);
- ``explode$`` makes a field, and a symbol, of every word of its string (a
  64 MiB string of one-letter words is 32 million fields, about 2 GB).

Each evaluates its arguments once (a check and a second evaluation could see
two values) and stops the rule's actions with CLIPS's evaluation error and a
``[CELLSUP2]`` message when its result would be over :data:`MAX_RESULT`
bytes (``explode$``: a string over :data:`MAX_EXPLODE` bytes). They are
installed by :func:`install_guards` in every environment that runs untrusted
text: the engine's (the Python API's ``Engine``, ``kb shell``, ``cellsup
run``) and the load trial's.
"""
from __future__ import annotations

import ctypes

from ..errors import EngineError
from . import _capi
from ._capi import ffi, lib
from .joins import MAX_RESULT, install_joins, refuse

__all__ = ["MAX_RESULT", "MAX_EXPLODE", "STR_REPLACE_MAX", "install_guards"]

#: the longest string one ``str-replace``, ``implode$``, ``str-cat`` or
#: ``sym-cat`` may make, in bytes (64 MiB); the biggest result of a call of
#: :mod:`.joins` too
#: the former name of :data:`MAX_RESULT`
STR_REPLACE_MAX = MAX_RESULT
#: the longest string ``explode$`` may split, in bytes (2 MiB): each word
#: becomes a field and a symbol of its own, some 30 bytes a character at worst
MAX_EXPLODE = MAX_RESULT // 32

_FLOAT, _INTEGER, _SYMBOL, _STRING, _INSTANCE_NAME = 0, 1, 2, 3, 8      # CLIPS's types
_LEXEMES = 0x4 | 0x8 | 0x100          # SYMBOL_BIT | STRING_BIT | INSTANCE_NAME_BIT
_NUMBERS = 0x1 | 0x2                  # FLOAT_BIT | INTEGER_BIT
_MAKE = {_SYMBOL: lib.CreateSymbol, _STRING: lib.CreateString, _INSTANCE_NAME: lib.CreateInstanceName}

def _c(library, name: str, args: list, result):
    """The C function ``name`` of ``library``, typed."""
    fn = getattr(library, name)
    fn.argtypes, fn.restype = args, result
    return fn


_strlen = _c(ctypes.CDLL(None), "strlen", [ctypes.c_void_p], ctypes.c_size_t)
_float_text = _c(_capi._SO, "FloatToString", [ctypes.c_void_p, ctypes.c_double], ctypes.c_char_p)
_integer_text = _c(_capi._SO, "LongIntegerToString", [ctypes.c_void_p, ctypes.c_longlong], ctypes.c_char_p)
_implode = _c(_capi._SO, "ImplodeMultifield", [ctypes.c_void_p, ctypes.c_void_p], ctypes.c_void_p)
_explode = _c(_capi._SO, "StringToMultifield", [ctypes.c_void_p, ctypes.c_void_p], ctypes.c_void_p)


def _refuse(env, result, why: str, limit: int = MAX_RESULT, empty=lib.CreateString) -> None:
    """Stop the call: CLIPS's evaluation error (it stops the rule's actions),
    ``why`` on stderr, ``empty`` (an empty string) as the value."""
    refuse(env, why, limit)
    if empty is not None:
        result.lexemeValue = empty(ffi.cast("Environment *", env), b"")


def _length(lexeme) -> int:
    return _strlen(int(ffi.cast("uintptr_t", lexeme.contents)))


def _str_replace(env, context, out) -> None:
    """CLIPS's ``str-replace``, refused when its result would be longer than
    :data:`MAX_RESULT`."""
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
    if size > MAX_RESULT:
        _refuse(env, result, f"str-replace refused: its result would be {size} bytes")
        return
    made = text.replace(old, new) if old else text
    result.lexemeValue = _MAKE.get(args[0].header.type, lib.CreateString)(env_ptr, made)


def _cat(make, name: str):
    """CLIPS's ``str-cat`` (``make``: CreateString) or ``sym-cat``
    (CreateSymbol): the text of each argument (a string, symbol, instance
    name, float or integer, as CLIPS writes it) joined, refused when it
    would be longer than :data:`MAX_RESULT`. Rule actions call these often:
    the common case costs a few microseconds."""
    value = ffi.new("UDFValue *")   # read at once after each argument: a nested call may reuse it
    nth, count, string, cast = lib.UDFNthArgument, lib.UDFArgumentCount, ffi.string, ffi.cast
    bits = _LEXEMES | _NUMBERS
    nothing = b"" if make is lib.CreateString else b"nil"

    def cat(env, context, out) -> None:
        ctx = cast("UDFContext *", context)
        parts, size = [], 0
        for n in range(1, count(ctx) + 1):
            if not nth(ctx, n, bits, value):
                cast("UDFValue *", out).lexemeValue = make(cast("Environment *", env), nothing)
                return   # CLIPS reported the argument's type and set its error
            kind = value.header.type
            if kind == _FLOAT:
                part = _float_text(env, value.floatValue.contents)
            elif kind == _INTEGER:
                part = _integer_text(env, value.integerValue.contents)
            else:
                part = string(value.lexemeValue.contents, MAX_RESULT + 1 - size)   # copied no further
            size += len(part)
            if size > MAX_RESULT:
                _refuse(env, cast("UDFValue *", out), f"{name} refused: its result would be over {MAX_RESULT} "
                        f"bytes", empty=make)
                return
            parts.append(part)
        cast("UDFValue *", out).lexemeValue = make(cast("Environment *", env), b"".join(parts))
    return cat


def _implode_size(value) -> int:
    """A bound on the length of ``(implode$ value)``, counted no further than
    past :data:`MAX_RESULT` (each string's length read once, however
    often the multifield holds it)."""
    fields = ffi.cast("CLIPSValue *", value.multifieldValue.contents)   # (declared [1] in C)
    lengths: dict[int, int] = {}
    size = 0
    for i in range(value.begin, value.begin + value.range):
        field = fields[i]
        kind = field.header.type
        if kind in (_SYMBOL, _STRING, _INSTANCE_NAME):
            where = int(ffi.cast("uintptr_t", field.lexemeValue))
            if where not in lengths:
                lengths[where] = _length(field.lexemeValue)
            size += lengths[where] * (2 if kind == _STRING else 1) + 3   # escapes, quotes or brackets, a space
        else:
            size += 64                         # a number or an address
        if size > MAX_RESULT:
            break
    return size


def _implode_guarded(env, context, out) -> None:
    """CLIPS's ``implode$``, refused when its result would be too long."""
    env_ptr = ffi.cast("Environment *", env)
    value = ffi.new("UDFValue *")
    result = ffi.cast("UDFValue *", out)
    if not lib.UDFNthArgument(ffi.cast("UDFContext *", context), 1, 0x10, value):   # MULTIFIELD_BIT
        result.lexemeValue = lib.CreateString(env_ptr, b"")
        return
    if _implode_size(value) > MAX_RESULT:
        _refuse(env, result, f"implode$ refused: its result would be over {MAX_RESULT} bytes")
        return
    result.lexemeValue = ffi.cast("CLIPSLexeme *", _implode(env, _capi.addr(value)))


def _explode_guarded(env, context, out) -> None:
    """CLIPS's ``explode$``, refused for a string longer than :data:`MAX_EXPLODE`."""
    env_ptr = ffi.cast("Environment *", env)
    value = ffi.new("UDFValue *")
    result = ffi.cast("UDFValue *", out)

    def empty() -> None:
        result.multifieldValue = lib.EmptyMultifield(env_ptr)
        result.begin, result.range = 0, 0

    if not lib.UDFNthArgument(ffi.cast("UDFContext *", context), 1, 0x8, value):   # STRING_BIT
        empty()
        return
    size = _length(value.lexemeValue)
    if size > MAX_EXPLODE:
        _refuse(env, result, f"explode$ refused: its string is {size} bytes", MAX_EXPLODE, empty=None)
        empty()
        return
    made = _explode(env, int(ffi.cast("uintptr_t", value.lexemeValue.contents)))
    if not made:
        empty()
        return
    result.multifieldValue = ffi.cast("Multifield *", made)
    result.begin, result.range = 0, result.multifieldValue.length


def _safe(fn, empty=lib.CreateString):
    """``fn`` as CLIPS may call it: an exception (which ctypes would drop,
    leaving the result unset) becomes CLIPS's evaluation error and an empty value."""
    def call(env, context, out) -> None:
        try:
            fn(env, context, out)
        except Exception:  # noqa: BLE001 - nothing may leave a C callback
            _capi._set_evaluation_error(env, True)
            result = ffi.cast("UDFValue *", out)
            if empty is None:
                result.multifieldValue = lib.EmptyMultifield(ffi.cast("Environment *", env))
                result.begin, result.range = 0, 0
            else:
                result.lexemeValue = empty(ffi.cast("Environment *", env), b"")
    return call


def _clips_own(c_name: str) -> int:
    return ctypes.cast(getattr(_capi._SO, c_name), ctypes.c_void_p).value


#: (CLIPS's name, its C function's name, the bounded one); kept referenced for as long as the process
_GUARDS = [(b"str-replace", b"StrReplaceFunction", _capi._UDF(_safe(_str_replace))),
           (b"implode$", b"ImplodeFunction", _capi._UDF(_safe(_implode_guarded))),
           (b"str-cat", b"StrCatFunction", _capi._UDF(_safe(_cat(lib.CreateString, "str-cat")))),
           (b"sym-cat", b"SymCatFunction", _capi._UDF(_safe(_cat(lib.CreateSymbol, "sym-cat"), lib.CreateSymbol))),
           (b"explode$", b"ExplodeFunction", _capi._UDF(_safe(_explode_guarded, None)))]
_OWN = {c_name: _clips_own(c_name.decode()) for _, c_name, _ in _GUARDS}


def _check_entry(slots, name: bytes, c_name: bytes, allowed) -> None:
    """EngineError unless ``slots`` (a function entry's pointers) is CLIPS's
    ``name`` as this build lays it out, its C function one of ``allowed``."""
    if slots is None or ctypes.string_at(slots[1]) != c_name or slots[3] not in allowed:
        raise EngineError(f"CLIPS's {name.decode()} function is not laid out as this clipspy build's should "
                          f"be; cellsup's engine supports clipspy {_capi.SUPPORTED} (CLIPS "
                          f"{_capi.SUPPORTED_CLIPS}) only")


def install_guards(env) -> None:
    """Have ``str-replace``, ``implode$``, ``str-cat``, ``sym-cat`` and
    ``explode$`` in ``env`` (a clipspy environment) bounded as the module
    says, and the joining calls of :mod:`.joins` as that module says;
    EngineError when their entries are not CLIPS's own as this build lays
    them out (see :func:`engine.clips._capi.guard_format`). Installing twice
    is harmless. Dynamic constraint checking is switched on too."""
    for name, c_name, mine in _GUARDS:
        entry = _capi._find_function(_capi.addr(env._env), name)
        slots = ctypes.cast(entry, ctypes.POINTER(ctypes.c_void_p)) if entry else None
        ours = ctypes.cast(mine, ctypes.c_void_p).value
        _check_entry(slots, name, c_name, (_OWN[c_name], ours))
        slots[3] = ours
    install_joins(env, _check_entry)
    # a slot given a value of the wrong type (through a function CLIPS cannot type when it
    # reads the rule) is CLIPS's run-time error in the rule that did it, not a value the
    # supervisor later fails to read; rules cannot switch this off
    env.eval("(set-dynamic-constraint-checking TRUE)")
