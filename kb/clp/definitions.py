"""The definitions pass: the functions and templates a CLIPS text defines.

The safety check of one file needs what the other files of its KB define
(their deffunctions may be called, their templates' nested lists are slots,
not calls): :func:`scan_definitions` reads that from a text, and
:func:`builtin_definitions` from the built-in rules every KB loads.
:func:`sound_template` tells whether CLIPS surely accepts a deftemplate.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from importlib.resources import files
from pathlib import Path

from .grammar import CONSTRUCTS
from .reader import INTEGER, NUMBER, Atom, ClpSyntaxError, SList, base_name, read_forms

__all__ = [
    "ClpDefinitions", "definitions_in", "scan_definitions", "builtin_definitions", "sound_template",
    "template_slot_names",
]


@dataclass
class ClpDefinitions:
    """Functions and templates a text defines, for checking the files that use them."""

    functions: set[str] = field(default_factory=set)
    templates: dict[str, set[str]] = field(default_factory=dict)

    def update(self, other: "ClpDefinitions") -> None:
        self.functions |= other.functions
        for name, slots in other.templates.items():
            self.templates.setdefault(name, set()).update(slots)


def definitions_in(items: list) -> ClpDefinitions:
    """The functions and templates (with slot names) the read ``items`` define."""
    defs = ClpDefinitions()
    for item in items:
        if not isinstance(item, SList) or item.head not in CONSTRUCTS or len(item.items) < 2:
            continue
        name_atom = item.items[1]
        if not (isinstance(name_atom, Atom) and name_atom.is_symbol):
            continue
        name = base_name(name_atom.text)
        if item.head in ("deffunction", "defgeneric", "defmethod"):
            defs.functions.add(name)
        elif item.head == "deftemplate":
            defs.templates[name] = template_slot_names(item)
    return defs


_TYPES = frozenset("SYMBOL STRING LEXEME INTEGER FLOAT NUMBER INSTANCE-NAME INSTANCE-ADDRESS INSTANCE "
                   "EXTERNAL-ADDRESS FACT-ADDRESS".split())
_RESERVED = frozenset({"test", "and", "or", "not", "exists", "forall", "logical", "object", "declare",
                       "initial-fact", "=>", "<-"})
# What each allowed-* facet takes (besides ?VARIABLE alone).
_ALLOWED: dict[str, object] = {
    "allowed-symbols": lambda a: _plain_symbol(a), "allowed-strings": lambda a: a.is_string,
    "allowed-lexemes": lambda a: a.is_string or _plain_symbol(a),
    "allowed-integers": lambda a: a.is_symbol and INTEGER.fullmatch(a.text) is not None,
    "allowed-floats": lambda a: a.is_symbol and NUMBER.fullmatch(a.text) is not None
    and INTEGER.fullmatch(a.text) is None,
    "allowed-numbers": lambda a: a.is_symbol and NUMBER.fullmatch(a.text) is not None,
    "allowed-values": lambda a: not a.is_variable,
}
# Functions whose value is one field: a default-dynamic of a single slot may call them.
_ONE_FIELD = frozenset({"gensym", "gensym*", "time", "random", "str-cat", "sym-cat", "+", "-", "*", "/",
                        "integer", "float", "abs", "max", "min", "round", "upcase", "lowcase"})


def _plain_symbol(a) -> bool:
    return isinstance(a, Atom) and a.is_symbol and not NUMBER.fullmatch(a.text) \
        and a.text not in ("&", "|", "~", ":", "=")


def _field_type(a: Atom) -> str:
    if a.is_string:
        return "STRING"
    if INTEGER.fullmatch(a.text):
        return "INTEGER"
    if NUMBER.fullmatch(a.text):
        return "FLOAT"
    return "SYMBOL" if _plain_symbol(a) and not a.text.startswith("[") else "?"


def _type_set(types: SList) -> set[str]:
    """The field types a ``(type ...)`` facet admits, its compound names spread out."""
    out: set[str] = set()
    for t in types.items[1:]:
        name = getattr(t, "text", "")
        out |= {"LEXEME": {"SYMBOL", "STRING"}, "NUMBER": {"INTEGER", "FLOAT"},
                "?VARIABLE": {"SYMBOL", "STRING", "INTEGER", "FLOAT"}}.get(name, {name})
    return out


def sound_template(node: SList) -> bool:
    """Whether CLIPS surely accepts this deftemplate (checked conservatively:
    no facet combination whose constraints could conflict). A template CLIPS
    refuses leaves its name an ordered fact whose nested lists are calls."""
    items = node.items[2:]
    if not _plain_symbol(node.items[1]) or base_name(node.items[1].text) in _RESERVED:
        return False
    if items and isinstance(items[0], Atom) and items[0].is_string:
        items = items[1:]
    names: set[str] = set()
    for slot in items:
        if not (isinstance(slot, SList) and slot.head in ("slot", "multislot") and len(slot.items) >= 2
                and _plain_symbol(slot.items[1]) and slot.items[1].text not in names):
            return False
        names.add(slot.items[1].text)
        single = slot.head == "slot"
        facets = slot.items[2:]
        heads = [f.head if isinstance(f, SList) else None for f in facets]
        if None in heads or len(set(heads)) != len(heads):
            return False
        types = next((f for f in facets if f.head == "type"), None)
        allowed = [f for f in facets if f.head in _ALLOWED]
        constraints = ([types] if types else []) + allowed
        if len(allowed) > 1 or ("default" in heads and "default-dynamic" in heads):
            return False
        type_set = _type_set(types) if types else None
        # the allowed values, as a set made once per slot (once per default value was quadratic)
        allowed_texts = {x.text for x in allowed[0].items[1:] if isinstance(x, Atom)} if allowed else None
        if types and allowed and not all(
                isinstance(a, Atom) and _field_type(a) in type_set for a in allowed[0].items[1:]):
            return False
        for f in facets:
            args = f.items[1:]
            if f.head == "type":
                if [getattr(a, "text", None) for a in args] != ["?VARIABLE"] and not (
                        args and all(_plain_symbol(a) and a.text in _TYPES for a in args)
                        and len({a.text for a in args}) == len(args)):
                    return False
            elif f.head in _ALLOWED:
                if [getattr(a, "text", None) for a in args] != ["?VARIABLE"] and not (
                        args and all(isinstance(a, Atom) and _ALLOWED[f.head](a) for a in args)):
                    return False
            elif f.head == "default":
                if len(args) == 1 and isinstance(args[0], Atom) and args[0].text in ("?NONE", "?DERIVE"):
                    continue
                if not all(isinstance(a, Atom) and not a.is_variable for a in args) \
                        or (single and len(args) != 1):
                    return False
                for a in args:  # a literal default must meet the slot's constraints
                    if types and _field_type(a) not in type_set:
                        return False
                    if allowed and a.text not in allowed_texts:
                        return False
            elif f.head == "default-dynamic":
                if constraints or (single and not (len(args) == 1 and (
                        (isinstance(args[0], Atom) and not args[0].is_variable)
                        or (isinstance(args[0], SList) and args[0].head in _ONE_FIELD)))):
                    return False
            else:
                return False
    return True


def template_slot_names(node: SList) -> set[str]:
    return {
        s.items[1].text for s in node.items[2:]
        if isinstance(s, SList) and s.head in ("slot", "multislot", "field", "multifield")
        and len(s.items) > 1 and isinstance(s.items[1], Atom)
    }


def scan_definitions(text: str) -> ClpDefinitions:
    """Deffunctions, generics and templates (with slot names) defined by ``text``.

    Unreadable text defines nothing (its syntax error is reported by :func:`check_clp`).

    >>> d = scan_definitions('(deftemplate t (slot a) (multislot b)) (deffunction half (?x) (/ ?x 2))')
    >>> sorted(d.functions), sorted(d.templates["t"])
    (['half'], ['a', 'b'])
    """
    try:
        return definitions_in(read_forms(text))
    except ClpSyntaxError:
        return ClpDefinitions()


def builtin_definitions() -> ClpDefinitions:
    """Definitions of the built-in ``kb/rules/*.clp``, the templates every KB file uses.

    Cached on the files' modification times, so an edited rule file is re-read.
    """
    rules = Path(str(files("kb"))) / "rules"
    stamp = []
    for p in sorted(rules.glob("*.clp")):
        try:
            stamp.append((str(p), p.stat().st_mtime_ns))
        except OSError:
            continue
    return _definitions_of(tuple(stamp))


@lru_cache(maxsize=4)
def _definitions_of(stamp: tuple[tuple[str, int], ...]) -> ClpDefinitions:
    defs = ClpDefinitions()
    for name, _ in stamp:
        try:
            defs.update(scan_definitions(Path(name).read_text(encoding="utf-8")))
        except (OSError, UnicodeDecodeError):
            continue
    return defs
