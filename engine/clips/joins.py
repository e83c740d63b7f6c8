"""Bounds on the CLIPS calls that join their arguments into one value.

:mod:`.guards` bounds the calls that make one long string. The calls here
make one long multifield, or a string from many arguments, and their result
can be far bigger than any value the rules hold: ``replace-member$`` puts its
substitute in place of every match (a product of two lengths), and
``create$``, ``insert$``, ``replace$``, ``union$`` and ``sort`` join as many
multifields as are written, or as a nested call hands them; ``format``
copies each argument into its result.

Each guard evaluates the call's arguments once, in CLIPS's order and with
CLIPS's own type checks, counts the bytes of the result they would make
(:data:`FIELD_BYTES` a field; ``format``: the characters of its control
string and arguments) and either refuses the call (CLIPS's evaluation error,
which stops the rule's actions, and a ``[CELLSUP2]`` message on stderr) or
hands the values, as constants, to CLIPS's own function, which answers as it
always does. Arguments are never evaluated twice: a check and a second
evaluation could see two different values.
"""
from __future__ import annotations

import ctypes

from . import _capi
from ._capi import ffi, lib
from .blame import _c_function, _error, _halted
from .budget import WATCHDOG

__all__ = ["MAX_RESULT", "FIELD_BYTES", "JOINS", "REFUSED", "refuse", "install_joins"]

#: the most bytes one guarded call (here and in :mod:`.guards`) may make (64 MiB)
MAX_RESULT = 1 << 26

#: bytes a field of a multifield takes (a CLIPSValue), the unit a joined
#: multifield is counted in
FIELD_BYTES = ffi.sizeof("CLIPSValue")

_ANY, _MULTIFIELD_BIT, _INTEGER_BIT, _LEXEME_BITS, _STRING_BIT = 0x3FF, 0x10, 0x2, 0x4 | 0x8, 0x8
_MULTIFIELD, _SYMBOL, _STRING, _INSTANCE_NAME, _VOID = 4, 2, 3, 8, 9

_UDF = "void(Environment *, UDFContext *, UDFValue *)"


_fcb_append = _c_function("FCBAppendUDFValue", "void(*)(FunctionCallBuilder *, UDFValue *)")
_mb_append = _c_function("MBAppendUDFValue", "void(*)(MultifieldBuilder *, UDFValue *)")
def _stopped(env) -> bool:
    return _error(env) or _halted(env)


_strlen = ctypes.CDLL(None).strlen
_strlen.argtypes, _strlen.restype = [ctypes.c_void_p], ctypes.c_size_t

# the environments whose next guarded call is CLIPS's own, made by a guard
# with constant arguments (see _hand_over)
_THROUGH: set[int] = set()


#: environment address -> why the last guarded call there was refused, set by
#: :func:`refuse` only (never read from text, which a rule can print): a load
#: that a refusal stopped reports it
REFUSED: dict[int, str] = {}


def refuse(env_address: int, why: str, limit: int = MAX_RESULT) -> None:
    """Stop a guarded call: CLIPS's evaluation error (it stops the rule's
    actions, or the construct being loaded), ``why`` on stderr and in :data:`REFUSED`."""
    text = f"{why}, over the {limit} one call may make"
    REFUSED[env_address] = text
    lib.WriteString(ffi.cast("Environment *", env_address), b"stderr", f"[CELLSUP2] {text}\n".encode())
    _capi._set_evaluation_error(env_address, True)


def _fields(value) -> int:
    kind = value.header.type
    return value.range if kind == _MULTIFIELD else 0 if kind == _VOID else 1   # (CLIPS joins no void)


def _items(value) -> list[tuple[int, int]]:
    """The fields of ``value`` as (type, address) pairs: CLIPS keeps one copy
    of every equal atom, so equal pairs are equal fields."""
    if value.header.type != _MULTIFIELD:
        return [(value.header.type, int(ffi.cast("uintptr_t", value.value)))]
    fields = ffi.cast("CLIPSValue *", value.multifieldValue.contents)
    return [(fields[i].header.type, int(ffi.cast("uintptr_t", fields[i].value)))
            for i in range(value.begin, value.begin + value.range)]


def _joined(values, first: int = 0) -> int:
    """Bytes of a multifield of every field of ``values[first:]``."""
    return sum(_fields(v) for v in values[first:]) * FIELD_BYTES


def _insert_size(values) -> int:
    return _joined(values[:1]) + _joined(values, 2)


def _replace_size(values) -> int:
    return _joined(values[:1]) + _joined(values, 3)


def _replace_member_size(values) -> int:
    """A bound on the bytes ``replace-member$`` makes: its multifield plus the
    substitute once for each place one of the searched values starts."""
    whole, substitute, searched = values[0], _fields(values[1]), values[2:]
    if whole.range * max(substitute, 1) * FIELD_BYTES <= MAX_RESULT:
        return whole.range * max(substitute, 1) * FIELD_BYTES   # whatever matches
    items = _items(whole)
    patterns = [_items(s) for s in searched if _fields(s)]
    heads = {p[0] for p in patterns}
    matches = 0
    for i, item in enumerate(items):
        if item in heads and any(items[i:i + len(p)] == p for p in patterns):
            matches += 1
    return (whole.range + matches * substitute) * FIELD_BYTES


def _text_length(value) -> int:
    kind = value.header.type
    if kind in (_SYMBOL, _STRING, _INSTANCE_NAME):
        return _strlen(int(ffi.cast("uintptr_t", value.lexemeValue.contents)))
    return 64 + 8 * _fields(value)   # a number, an address or a multifield's printed form is short


def _format_size(values) -> int:
    """A bound on the bytes ``format`` makes: its control string (each
    directive's width is at most 99, which the control check enforces), and
    every argument's text."""
    control = ffi.string(values[1].lexemeValue.contents)
    check = _capi._check_control
    if check is not None and check(control.decode("utf-8", "replace")) is not None:
        return 0   # the control check CLIPS's format is behind refuses it, with its own reason
    return len(control) + 100 * control.count(b"%") + sum(_text_length(v) for v in values[2:])


#: CLIPS's name, its C function's name, the types of the arguments (the last
#: repeats), the result's size in bytes from the evaluated arguments, and
#: whether the result is a multifield
JOINS = [(b"create$", b"CreateFunction", [_ANY], lambda v: _joined(v), True),
         (b"insert$", b"InsertFunction", [_MULTIFIELD_BIT, _INTEGER_BIT, _ANY], _insert_size, True),
         (b"replace$", b"ReplaceFunction", [_MULTIFIELD_BIT, _INTEGER_BIT, _INTEGER_BIT, _ANY], _replace_size,
          True),
         (b"union$", b"UnionFunction", [_MULTIFIELD_BIT], lambda v: _joined(v), True),
         (b"replace-member$", b"ReplaceMemberFunction", [_MULTIFIELD_BIT, _ANY], _replace_member_size, True),
         (b"sort", b"SortFunction", [_LEXEME_BITS, _ANY], lambda v: 2 * _joined(v, 1), True),
         (b"format", b"FormatFunction", [_ANY, _STRING_BIT, _ANY], _format_size, False)]


def _empty(env, out, multifield: bool) -> None:
    result = ffi.cast("UDFValue *", out)
    env_ptr = ffi.cast("Environment *", env)
    if multifield:
        result.multifieldValue = lib.EmptyMultifield(env_ptr)
        result.begin, result.range = 0, 0
    else:
        result.lexemeValue = lib.CreateString(env_ptr, b"")


def _evaluate(context, kinds: list[int]) -> list | None:
    """Every argument of the call, evaluated once with CLIPS's type check
    (None: CLIPS reported a wrong one and set its error)."""
    ctx = ffi.cast("UDFContext *", context)
    values = []
    for n in range(1, lib.UDFArgumentCount(ctx) + 1):
        value = ffi.new("UDFValue *")
        if not lib.UDFNthArgument(ctx, n, kinds[min(n, len(kinds)) - 1], value) or _stopped(ctx.environment):
            return None   # (an argument's own call stopped: the run is over, the rest is not made)
        values.append(value)
    return values


def _hand_over(env, name: bytes, values, out, multifield: bool) -> None:
    """CLIPS's own ``name`` called with ``values`` as constants, its value in ``out``."""
    env_ptr = ffi.cast("Environment *", env)
    fcb = lib.CreateFunctionCallBuilder(env_ptr, len(values))
    got = ffi.new("CLIPSValue *")
    try:
        for value in values:
            _fcb_append(fcb, value)
        _THROUGH.add(_capi.addr(env))
        lib.FCBCall(fcb, name, got)
    finally:
        _THROUGH.discard(_capi.addr(env))
        lib.FCBDispose(fcb)
    result = ffi.cast("UDFValue *", out)
    if got.value == ffi.NULL:
        _empty(env, out, multifield)
        return
    result.value = got.value
    if got.header.type == _MULTIFIELD:
        result.begin, result.range = 0, got.multifieldValue.length


_create_multifield = _c_function("CreateMultifield", "Multifield *(*)(Environment *, size_t)")


def _create(env, values, out) -> None:
    """``create$`` of ``values``, as CLIPS's own makes it (no call to hand
    over): one multifield of just the size needed, each multifield's fields
    copied in one go."""
    total = sum(_fields(v) for v in values)
    if not total:
        out.multifieldValue = lib.EmptyMultifield(env)
        out.begin, out.range = 0, 0
        return
    made = _create_multifield(env, total)
    into = ffi.cast("CLIPSValue *", made.contents)
    at = 0
    for value in values:
        if value.header.type == _MULTIFIELD:
            fields = ffi.cast("CLIPSValue *", value.multifieldValue.contents)
            ffi.memmove(into + at, fields + value.begin, value.range * FIELD_BYTES)
            at += value.range
        elif value.header.type != _VOID:
            into[at].value = value.value
            at += 1
    out.multifieldValue = made
    out.begin, out.range = 0, total


def _guard(name: bytes, own_address: int, kinds, size_of, multifield: bool):
    own = ffi.cast("void(*)" + _UDF[4:], own_address)
    label = name.decode()
    build = _create if name == b"create$" else None

    @ffi.callback(_UDF)
    def call(env, context, out) -> None:
        if _THROUGH and _capi.addr(env) in _THROUGH:   # the call _hand_over made: constant arguments
            _THROUGH.discard(_capi.addr(env))
            own(env, context, out)
            return
        try:
            values = _evaluate(context, kinds)
            if values is None:
                _empty(env, out, multifield)
                return
            size, limit = size_of(values), MAX_RESULT
            if size <= limit and WATCHDOG.over(_capi.addr(env), size):
                _capi._set_evaluation_error(_capi.addr(env), True)   # the run's memory budget: halted
                _empty(env, out, multifield)
                return
            if size > limit:
                refuse(_capi.addr(env), f"{label} refused: its result would be {size} bytes", limit)
                _empty(env, out, multifield)
                return
            if build is not None:
                build(env, values, out)
            else:
                _hand_over(env, name, values, out, multifield)
        except Exception:  # noqa: BLE001 - nothing may leave a C callback
            _capi._set_evaluation_error(_capi.addr(env), True)
            _empty(env, out, multifield)
    return call


def _own(c_name: bytes) -> int:
    return ctypes.cast(getattr(_capi._SO, c_name.decode()), ctypes.c_void_p).value


# format's entry may already be the control-string check of _capi.guard_format,
# which then calls CLIPS's own: the guard here hands over to whatever was there
_MADE: dict[tuple[bytes, int], object] = {}


def install_joins(env, check) -> None:
    """Have the calls of :data:`JOINS` in ``env`` (a clipspy environment)
    bounded; ``check(entry slots, name, C name, allowed)`` verifies an entry is
    laid out as this build's. Installing twice is harmless."""
    for name, c_name, kinds, size_of, multifield in JOINS:
        entry = _capi._find_function(_capi.addr(env._env), name)
        slots = ctypes.cast(entry, ctypes.POINTER(ctypes.c_void_p)) if entry else None
        mine = {_capi.addr(g) for (n, _), g in _MADE.items() if n == name}
        if slots is not None and slots[3] in mine:
            continue
        before = {_own(c_name)}
        if name == b"format":
            before.add(ctypes.cast(_capi._GUARDED, ctypes.c_void_p).value)
        check(slots, name, c_name, before)
        key = (name, slots[3])
        if key not in _MADE:
            _MADE[key] = _guard(name, slots[3], kinds, size_of, multifield)
        slots[3] = _capi.addr(_MADE[key])
