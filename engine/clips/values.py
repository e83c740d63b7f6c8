"""Value conversion between Python and CLIPS: plain Python from clipspy values
and C structs, CLIPS source text from Python values, and Python values written
into CLIPS's C value structs (for facts asserted and modified without parsing).

>>> format_value(["robot-1", "a b", 3, None])
'robot-1 "a b" 3 nil'
"""
from __future__ import annotations

import re
import sys
from typing import Any

import clips
from clips.common import environment_builder

from ._capi import ffi, lib

__all__ = ["NUMBER_RE", "is_symbol_text", "to_python", "unpin", "format_value", "plain",
           "slot_mode", "Writer", "SYM", "STR", "AUTO"]

#: a CLIPS number (integer or float) as a whole token
NUMBER_RE = re.compile(r"[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)$")
# what ends a symbol or is a token of its own in CLIPS's reader (a '<' ends
# one after its first character): a symbol holding one of these is written
# as a string, so it stays one field
_BAD_IN_SYMBOL = re.compile(r'[\s()&|~;"<\x00-\x1f\x7f]')


def is_symbol_text(text: str) -> bool:
    """True when ``text`` can be written as a bare CLIPS symbol."""
    return bool(text) and not _BAD_IN_SYMBOL.search(text) and text[0] not in "?$" \
        and not NUMBER_RE.match(text)


def to_python(value: Any) -> Any:
    """A clipspy value as plain Python: symbols and strings -> str, multifields -> list.

    A fact becomes its index and its clipspy wrapper is released (see :func:`unpin`).
    """
    if isinstance(value, str):
        return str(value)
    if isinstance(value, tuple):
        return [to_python(v) for v in value]
    if isinstance(value, (clips.facts.Fact,)):
        index = value.index
        unpin(value)
        return index
    return value


def unpin(fact) -> None:
    """Give back, now, the hold a clipspy ``Fact`` wrapper has on its CLIPS fact.

    A wrapper calls ``RetainFact`` when made, but clipspy 1.0.6's ``Fact.__del__``
    calls the one-argument ``ReleaseFact`` with two arguments and swallows the
    TypeError: the fact stays busy for the environment's life. CLIPS then never
    frees it once retracted, and ``DestroyEnvironment`` cannot free the
    multifields of such facts ("[ENVRNMNT8] Environment data not fully
    deallocated"). Removing ``_fact`` makes the wrapper's own ``__del__`` a no-op,
    so this stays right should clipspy fix its release.
    """
    ptr = fact._fact
    del fact._fact
    lib.ReleaseFact(ptr)


def format_value(value: Any) -> str:
    """A Python value as CLIPS source text (strings quoted, lists space-joined)."""
    if isinstance(value, (list, tuple)):
        return " ".join(format_value(v) for v in value)
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, (int, float)):
        return repr(value)
    if value is None:
        return "nil"
    text = str(value)
    if isinstance(value, clips.Symbol) or is_symbol_text(text):
        return text
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


_T = clips.common.CLIPSType
_LEXEME_TYPES = frozenset({int(_T.SYMBOL), int(_T.STRING), int(_T.INSTANCE_NAME)})
_FLOAT_TYPE, _INTEGER_TYPE = int(_T.FLOAT), int(_T.INTEGER)
_MULTIFIELD_TYPE, _FACT_ADDRESS_TYPE = int(_T.MULTIFIELD), int(_T.FACT_ADDRESS)


#: a decoded text at least this long is one object in the whole process, whatever
#: the facts and reads holding it (CLIPS too keeps one copy of equal strings)
LONG_TEXT = 4096
_LONG: dict[str, str] = {}
_LONG_PRUNE = [64]   # the table's size at which its texts nobody else holds are let go


def _one_copy(text: str) -> str:
    """``text``, or the equal long text already held: 60 facts holding one
    16 MiB string are read into one Python string, not 60 (kept by the fact
    list and the firing records run after run)."""
    held = _LONG.get(text)
    if held is not None:
        return held
    if len(_LONG) >= _LONG_PRUNE[0]:
        # a text only this table holds has 4 references here: key and value (one object), the
        # comprehension's name and getrefcount's own
        for key in [k for k in _LONG if sys.getrefcount(k) <= 4]:
            del _LONG[key]
        _LONG_PRUNE[0] = max(64, 2 * len(_LONG))
    _LONG[text] = text
    return text


def _text(where, seen: dict | None) -> str:
    """The text of the lexeme at ``where``, decoded once per read (``seen``: a
    lexeme's address -> its text; a cffi pointer hashes by its address), and
    one object in the process when it is long."""
    text = None if seen is None else seen.get(where)
    if text is None:
        text = ffi.string(where.contents).decode()
        if len(text) >= LONG_TEXT:
            text = _one_copy(text)
        if seen is not None:
            seen[where] = text
    return text


def _fields(env_ptr, mf, seen: dict) -> list:
    """A multifield's fields as plain Python, each distinct string decoded once
    (``seen``: a lexeme's address -> its text, shared by the whole read):
    CLIPS keeps one copy of equal strings, and a multifield of a few KB can
    hold one 16 MiB string 512 times (8 GiB decoded field by field)."""
    out = []
    lexemes, base = _LEXEME_TYPES, mf.contents
    for i in range(mf.length):
        f = base + i
        if f.header.type in lexemes:
            out.append(_text(f.lexemeValue, seen))
        else:
            out.append(plain(env_ptr, f, seen))
    return out


def plain(env_ptr, v, seen: dict | None = None) -> Any:
    """A CLIPSValue as plain Python, read straight from the C struct (what
    ``to_python(clips.values.python_value(...))`` gives, without the objects).
    ``seen``: the strings decoded so far in this read (a fact's slots), by
    the address CLIPS keeps each at: a fact of 64 slots, or of 16 fields,
    each holding one 16 MiB string is decoded once, not 64 or 16 times, out
    of sight of the memory budget, which weighs what CLIPS holds."""
    t = v.header.type
    if t in _LEXEME_TYPES:
        return _text(v.lexemeValue, seen)
    if t == _INTEGER_TYPE:
        return v.integerValue.contents
    if t == _FLOAT_TYPE:
        return v.floatValue.contents
    if t == _MULTIFIELD_TYPE:
        return _fields(env_ptr, v.multifieldValue, {} if seen is None else seen)
    if t == _FACT_ADDRESS_TYPE:
        return lib.FactIndex(v.factValue)
    return to_python(clips.values.python_value(env_ptr, v))


# Slot modes: how a Python str is written into a slot.
SYM, STR, AUTO = 0, 1, 2


def slot_mode(types: tuple) -> int:
    """The mode of a slot of CLIPS types ``types``: symbol, string, or either by its text."""
    has_sym, has_str = "SYMBOL" in types, "STRING" in types
    if has_sym and not has_str:
        return SYM
    if has_str and not has_sym:
        return STR
    return AUTO


class Writer:
    """Writes Python values into CLIPSValue structs of one environment."""

    __slots__ = ("env", "ptr", "val", "item")

    def __init__(self, env: clips.Environment):
        self.env = env
        self.ptr = env._env
        self.val = ffi.new("CLIPSValue *")
        self.item = ffi.new("CLIPSValue *")

    def atom(self, value: Any, mode: int):
        ptr = self.ptr
        t = type(value)   # the common exact types first (a feature's float, a count), then the general checks
        if t is float:
            return lib.CreateFloat(ptr, value)
        if t is int:
            return lib.CreateInteger(ptr, value)
        if isinstance(value, str):
            if isinstance(value, clips.Symbol):
                return lib.CreateSymbol(ptr, value.encode())
            if mode == SYM or (mode == AUTO and is_symbol_text(value)):
                return lib.CreateSymbol(ptr, value.encode())
            return lib.CreateString(ptr, value.encode())
        if isinstance(value, bool):
            return lib.CreateBoolean(ptr, value)
        if isinstance(value, int):
            return lib.CreateInteger(ptr, value)
        if isinstance(value, float):
            return lib.CreateFloat(ptr, value)
        if value is None:
            return lib.CreateSymbol(ptr, b"nil")
        raise TypeError(f"cannot write {type(value).__name__} {value!r} into a CLIPS slot")

    def value(self, value: Any, mode: int):
        """Fill ``self.val`` with ``value`` (a list/tuple becomes a multifield)."""
        if isinstance(value, (list, tuple)):
            if not value:
                self.val.value = lib.EmptyMultifield(self.ptr)
                return self.val
            mb = environment_builder(self.ptr, "multifield")
            lib.MBReset(mb)
            for item in value:
                self.item.value = self.atom(item, mode)
                lib.MBAppend(mb, self.item)
            self.val.value = lib.MBCreate(mb)
        else:
            self.val.value = self.atom(value, mode)
        return self.val
