"""The shape of every CLIPS construct, checked before any text reaches CLIPS.

CLIPS's ``load`` does not stop at a construct it cannot parse: it scans on for
the next ``(`` followed by a construct keyword, even inside the broken
construct, and parses (and runs the load-time code of) what it finds there.
So the safety check refuses two things the walker of :mod:`kb.clp.safety` would
otherwise take as data:

- ``KB405``: a construct keyword (``defglobal``, ``defrule``, ...) right after
  a ``(`` anywhere inside another construct or expression, whatever the
  position: CLIPS's error recovery would read it as a construct of its own
  (found by :mod:`kb.clp.hidden`);
- ``KB406``: a construct that is not well formed by CLIPS's grammar (its name,
  comment, parameter list, slots and facets, ``defmodule`` lists, ``defclass``
  parts, ``defglobal`` assignments, a rule's conditions and ``=>``): CLIPS
  would refuse it, so it has no business reaching CLIPS.

Both are checked on the list structure :func:`kb.clp.reader.read_forms` reads,
whose tokens are CLIPS's own (strings, comments, ``\\r`` line ends).

>>> from kb.clp.reader import read_forms
>>> [m for _, _, m in grammar_problems(read_forms('(deffunction f (?a 1) ?a)'))]
["deffunction 'f': its parameter list may hold only variables ('1' is not one)"]
"""
from __future__ import annotations

import re
from typing import Iterator

from .reader import INTEGER, NUMBER

__all__ = ["CONSTRUCTS", "grammar_problems"]

CONSTRUCTS = frozenset({
    "defrule", "deftemplate", "deffacts", "defglobal", "deffunction", "defgeneric", "defmethod",
    "defclass", "defmessage-handler", "definstances", "defmodule",
})

_SINGLE_VAR = re.compile(r"\?[^\s?$*&|~<()\";]+")
_MULTI_VAR = re.compile(r"\$\?[^\s?$*&|~<()\";]+")
_GLOBAL_VAR = re.compile(r"\?\*[^\s?$&|~<()\";]+\*")
_TYPES = frozenset("SYMBOL STRING LEXEME INTEGER FLOAT NUMBER INSTANCE-NAME INSTANCE-ADDRESS INSTANCE "
                   "EXTERNAL-ADDRESS FACT-ADDRESS".split())
_CONSTRAINT_FACETS = frozenset({
    "type", "allowed-symbols", "allowed-strings", "allowed-lexemes", "allowed-integers",
    "allowed-floats", "allowed-numbers", "allowed-instance-names", "allowed-values", "allowed-classes", "range",
    "cardinality",
})
_TEMPLATE_FACETS = _CONSTRAINT_FACETS | {"default", "default-dynamic"}
_CLASS_FACETS = _TEMPLATE_FACETS | {
    "storage", "access", "propagation", "source", "pattern-match", "visibility", "create-accessor",
    "override-message", "allowed-classes",
}
_FACET_WORDS = {
    "storage": {"local", "shared"}, "access": {"read-write", "read-only", "initialize-only"},
    "propagation": {"inherit", "no-inherit"}, "source": {"exclusive", "composite"},
    "pattern-match": {"reactive", "non-reactive"}, "visibility": {"public", "private"},
    "create-accessor": {"?NONE", "read", "write", "read-write"},
}
_HANDLER_TYPES = frozenset({"around", "before", "primary", "after"})
_CONSTRUCT_TYPES = frozenset({"deftemplate", "defclass", "defglobal", "deffunction", "defgeneric"})
_CE_HEADS = frozenset({"not", "and", "or", "exists", "forall", "logical", "test", "object"})


def _is_atom(x) -> bool:
    return not hasattr(x, "items")


def _symbol(x) -> bool:
    """A plain symbol: not a string, number, variable or connective."""
    return _is_atom(x) and not x.is_string and not x.text.startswith(("?", "$?")) \
        and not NUMBER.fullmatch(x.text) and x.text not in ("&", "|", "~", "=", ":", "<-", "=>")


def _show(x) -> str:
    if _is_atom(x):
        return x.text if len(x.text) <= 40 else x.text[:37] + "..."
    return "(" + (x.items[0].text if x.items and _is_atom(x.items[0]) else "") + " ...)"


def grammar_problems(items: list) -> Iterator[tuple[int, str, str]]:
    """``(line, kind, message)`` for each top-level construct CLIPS's grammar refuses."""
    for node in items:
        if _is_atom(node) or not node.items or not _is_atom(node.items[0]) \
                or node.items[0].text not in CONSTRUCTS:
            continue
        kind = node.items[0].text
        check = _CHECKS[kind]
        for line, message in check(node):
            yield (line or node.line), kind, message


def _name(node, what: str):
    if len(node.items) < 2 or not _symbol(node.items[1]):
        got = _show(node.items[1]) if len(node.items) > 1 else "nothing"
        yield node.line, f"{what} needs a name (a symbol), not {got}"


def _skip_comment(items: list, at: int) -> int:
    return at + 1 if at < len(items) and _is_atom(items[at]) and items[at].is_string else at


def _params(lst, who: str, method: bool = False):
    """A parameter list: ``?a ?b $?rest`` (methods: ``(?a TYPE... query)`` too)."""
    if _is_atom(lst):
        yield lst.line, f"{who}: expected its parameter list, found '{_show(lst)}'"
        return
    for i, p in enumerate(lst.items):
        if _is_atom(p):
            last = i == len(lst.items) - 1
            ok = (_SINGLE_VAR.fullmatch(p.text) or (last and (_MULTI_VAR.fullmatch(p.text)
                                                             or (method and p.text == "$?")))) \
                and not p.is_string and not _GLOBAL_VAR.fullmatch(p.text)
            if not ok:
                yield p.line, f"{who}: its parameter list may hold only variables ('{_show(p)}' is not one)"
        elif method and p.items and _is_atom(p.items[0]) and (
                _SINGLE_VAR.fullmatch(p.items[0].text) or _MULTI_VAR.fullmatch(p.items[0].text)):
            for r in p.items[1:]:
                if _is_atom(r) and not _symbol(r):
                    yield r.line, f"{who}: parameter restriction '{_show(r)}' is not a class name"
        else:
            yield p.line, f"{who}: its parameter list may hold only variables ('{_show(p)}' is not one)"


def _c_function(node):
    yield from _name(node, "deffunction")
    at = _skip_comment(node.items, 2)
    if at >= len(node.items):
        yield node.line, "deffunction needs a parameter list"
        return
    yield from _params(node.items[at], f"deffunction '{_show(node.items[1])}'")


def _c_generic(node):
    yield from _name(node, "defgeneric")
    at = _skip_comment(node.items, 2)
    if at < len(node.items):
        yield node.items[at].line, f"defgeneric takes only a name and a comment, not '{_show(node.items[at])}'"


def _c_method(node):
    yield from _name(node, "defmethod")
    items = node.items
    at = 2
    if at < len(items) and _is_atom(items[at]) and INTEGER.fullmatch(items[at].text):
        at += 1
    at = _skip_comment(items, at)
    if at >= len(items):
        yield node.line, "defmethod needs a parameter list"
        return
    yield from _params(items[at], f"defmethod '{_show(items[1])}'", method=True)


def _c_handler(node):
    items = node.items
    yield from _name(node, "defmessage-handler")
    if len(items) < 3 or not _symbol(items[2]):
        yield node.line, "defmessage-handler needs a class and a message name"
        return
    at = 3
    if at < len(items) and _is_atom(items[at]) and not items[at].is_string:
        if items[at].text not in _HANDLER_TYPES:
            yield items[at].line, f"defmessage-handler: '{_show(items[at])}' is not a handler type " \
                                  f"(around, before, primary, after)"
        at += 1
    at = _skip_comment(items, at)
    if at >= len(items):
        yield node.line, "defmessage-handler needs a parameter list"
        return
    yield from _params(items[at], f"message handler '{_show(items[1])} {_show(items[2])}'")


def _facet(f, allowed: frozenset[str], who: str):
    if _is_atom(f) or not f.items or not _is_atom(f.items[0]) or f.items[0].text not in allowed:
        yield f.line, f"{who}: '{_show(f)}' is not a slot facet"
        return
    head, args = f.items[0].text, f.items[1:]
    if head in ("default", "default-dynamic"):
        return
    for a in args:
        if not _is_atom(a):
            yield a.line, f"{who}: facet '{head}' takes only constants, not '{_show(a)}'"
            return
    texts = [a.text for a in args]
    if not args and head not in ("allowed-values",):
        yield f.line, f"{who}: facet '{head}' needs a value"
    elif head == "type" and texts != ["?VARIABLE"] and not all(
            t in _TYPES and not a.is_string for t, a in zip(texts, args)):
        yield f.line, f"{who}: facet 'type' takes type names ({', '.join(sorted(_TYPES))}) or ?VARIABLE"
    elif head in ("range", "cardinality") and (len(args) != 2 or not all(
            t == "?VARIABLE" or (not a.is_string and (INTEGER if head == "cardinality" else NUMBER).fullmatch(t))
            for t, a in zip(texts, args))):
        yield f.line, f"{who}: facet '{head}' takes two numbers (or ?VARIABLE)"
    elif head in _FACET_WORDS and (len(args) != 1 or texts[0] not in _FACET_WORDS[head]):
        yield f.line, f"{who}: facet '{head}' takes one of {', '.join(sorted(_FACET_WORDS[head]))}"
    elif head == "override-message" and (len(args) != 1 or not (_symbol(args[0]) or texts[0] == "?DEFAULT")):
        yield f.line, f"{who}: facet 'override-message' takes a message name"


def _slot(s, heads: tuple[str, ...], facets: frozenset[str], who: str):
    if _is_atom(s) or not s.items or not _is_atom(s.items[0]) or s.items[0].text not in heads:
        yield s.line, f"{who}: expected a slot ({', '.join(heads)}), found '{_show(s)}'"
        return
    if len(s.items) < 2 or not _symbol(s.items[1]):
        yield s.line, f"{who}: a slot needs a name (a symbol)"
        return
    for f in s.items[2:]:
        yield from _facet(f, facets, f"{who} slot '{_show(s.items[1])}'")


def _c_template(node):
    yield from _name(node, "deftemplate")
    items = node.items
    for s in items[_skip_comment(items, 2):]:
        yield from _slot(s, ("slot", "multislot", "field", "multifield"), frozenset(_TEMPLATE_FACETS),
                         f"deftemplate '{_show(items[1])}'")


def _c_class(node):
    yield from _name(node, "defclass")
    items = node.items
    who = f"defclass '{_show(items[1])}'" if len(items) > 1 else "defclass"
    for part in items[_skip_comment(items, 2):]:
        head = part.items[0].text if not _is_atom(part) and part.items and _is_atom(part.items[0]) else None
        if head == "is-a":
            if len(part.items) < 2 or not all(_symbol(c) for c in part.items[1:]):
                yield part.line, f"{who}: 'is-a' takes class names"
        elif head == "role":
            if len(part.items) != 2 or not _is_atom(part.items[1]) \
                    or part.items[1].text not in ("concrete", "abstract"):
                yield part.line, f"{who}: 'role' takes concrete or abstract"
        elif head == "pattern-match":
            if len(part.items) != 2 or not _is_atom(part.items[1]) \
                    or part.items[1].text not in ("reactive", "non-reactive"):
                yield part.line, f"{who}: 'pattern-match' takes reactive or non-reactive"
        elif head in ("slot", "single-slot", "multislot"):
            yield from _slot(part, ("slot", "single-slot", "multislot"), frozenset(_CLASS_FACETS), who)
        elif head == "message-handler":
            rest = part.items[1:]
            if not rest or not _symbol(rest[0]) or len(rest) > 3 or (
                    len(rest) > 1 and not (_is_atom(rest[1]) and (rest[1].text in _HANDLER_TYPES
                                                                    or rest[1].is_string))) \
                    or not all(_is_atom(r) for r in rest):
                yield part.line, f"{who}: 'message-handler' takes a name and a handler type"
        else:
            yield part.line, f"{who}: '{_show(part)}' is not part of a defclass"


def _c_facts(node):
    yield from _name(node, "deffacts")
    items = node.items
    for f in items[_skip_comment(items, 2):]:
        if _is_atom(f) or not f.items or not _symbol(f.items[0]):
            yield f.line, f"deffacts '{_show(items[1])}': '{_show(f)}' is not a fact"


def _c_instances(node):
    yield from _name(node, "definstances")
    items = node.items
    at = 2
    if at < len(items) and _is_atom(items[at]) and items[at].text == "active":
        at += 1
    for inst in items[_skip_comment(items, at):]:
        if _is_atom(inst) or not inst.items:
            yield inst.line, f"definstances '{_show(items[1])}': '{_show(inst)}' is not an instance"


def _c_global(node):
    items = node.items[1:]
    if items and _symbol(items[0]):
        items = items[1:]            # the module
    i = 0
    while i < len(items):
        var = items[i]
        if not (_is_atom(var) and not var.is_string and _GLOBAL_VAR.fullmatch(var.text)):
            yield var.line, f"defglobal: expected a global variable ?*name*, found '{_show(var)}'"
            return
        if i + 1 >= len(items) or not (_is_atom(items[i + 1]) and items[i + 1].text == "="
                                       and not items[i + 1].is_string):
            yield var.line, f"defglobal: '{var.text}' needs '= value'"
            return
        if i + 2 >= len(items):
            yield var.line, f"defglobal: '{var.text}' needs a value"
            return
        i += 3


def _c_module(node):
    yield from _name(node, "defmodule")
    items = node.items
    for part in items[_skip_comment(items, 2):]:
        head = part.items[0].text if not _is_atom(part) and part.items and _is_atom(part.items[0]) else None
        if head not in ("export", "import"):
            yield part.line, f"defmodule '{_show(items[1])}': '{_show(part)}' is not an export or import list"
            continue
        rest = part.items[1:]
        if head == "import":
            if not rest or not _symbol(rest[0]):
                yield part.line, f"defmodule '{_show(items[1])}': 'import' needs a module name"
                continue
            rest = rest[1:]
        if not _port_spec(rest):
            yield part.line, (f"defmodule '{_show(items[1])}': '{head}' takes ?ALL, ?NONE, or a construct "
                              f"type with ?ALL, ?NONE or names")


def _port_spec(rest: list) -> bool:
    if not all(_is_atom(r) and not r.is_string for r in rest):
        return False
    texts = [r.text for r in rest]
    if texts in (["?ALL"], ["?NONE"]):
        return True
    if not texts or texts[0] not in _CONSTRUCT_TYPES:
        return False
    tail = texts[1:]
    return tail in (["?ALL"], ["?NONE"]) or (bool(tail) and all(_symbol(r) for r in rest[1:]))


def _c_rule(node):
    yield from _name(node, "defrule")
    items = node.items
    body = items[_skip_comment(items, 2):]
    arrows = [i for i, x in enumerate(body) if _is_atom(x) and x.text == "=>" and not x.is_string]
    if len(arrows) != 1:
        yield node.line, "defrule needs exactly one '=>'" if not arrows else "defrule has more than one '=>'"
        return
    lhs = body[:arrows[0]]
    who = f"defrule '{_show(items[1])}'"
    i = 0
    first = True
    while i < len(lhs):
        x = lhs[i]
        if _is_atom(x):
            if _SINGLE_VAR.fullmatch(x.text) and not x.is_string and i + 2 < len(lhs) \
                    and _is_atom(lhs[i + 1]) and lhs[i + 1].text == "<-" and not _is_atom(lhs[i + 2]):
                i += 3
                first = False
                continue
            yield x.line, f"{who}: '{_show(x)}' is not a conditional element"
            return
        head = x.items[0].text if x.items and _is_atom(x.items[0]) else None
        if not x.items or (head is None) or (not _symbol(x.items[0]) and head not in _CE_HEADS):
            yield x.line, f"{who}: '{_show(x)}' is not a conditional element"
            return
        if head == "declare" and not first:
            yield x.line, f"{who}: 'declare' must come first among the conditions"
            return
        if head == "declare":
            for d in x.items[1:]:
                if _is_atom(d) or not d.items or not _is_atom(d.items[0]) \
                        or d.items[0].text not in ("salience", "auto-focus") or len(d.items) != 2:
                    yield d.line, f"{who}: 'declare' takes (salience N) and (auto-focus TRUE|FALSE)"
                    return
        first = False
        i += 1


_CHECKS = {
    "defrule": _c_rule, "deftemplate": _c_template, "deffacts": _c_facts, "defglobal": _c_global,
    "deffunction": _c_function, "defgeneric": _c_generic, "defmethod": _c_method, "defclass": _c_class,
    "defmessage-handler": _c_handler, "definstances": _c_instances, "defmodule": _c_module,
}
