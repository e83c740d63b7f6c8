"""Which values of a template's slot an environment's constructs can read.

:func:`slot_constants` reads the text of every rule, function, generic
method and message handler of an environment and gives the values that the
patterns of a template name for one slot, e.g. the feature names the learned
rules test (``(feature (episode ?e) (name mean_Fx_1of3) (value ?v))``).
Facts of that template with another value in that slot cannot take part in
any match, so a caller may leave them out. The answer is None, "any value may
be read", as soon as one use of the template is not such a pattern: a pattern
that leaves the slot open or constrains it (``(name ?n)``, ``(name a|b)``), a
fact-set query (``(do-for-all-facts ((?f feature)) ...)``), a call of
``get-fact-list`` (every fact), any other mention outside a string.

>>> import clips
>>> env = clips.Environment()
>>> env.build('(deftemplate f (slot name) (slot value))')
>>> env.build('(defrule r (f (name a) (value ?v)) (not (f (name b))) => (printout t ?v))')
>>> sorted(slot_constants(env, "f", "name"))
['a', 'b']
>>> env.build('(defrule s (f (name ?n)) => (printout t ?n))')
>>> print(slot_constants(env, "f", "name"))
None
"""
from __future__ import annotations

import re
from typing import Iterator

import clips

__all__ = ["slot_constants"]

_STRING = re.compile(r'"(?:[^"\\]|\\.)*"')
# a CLIPS symbol ends at white space, a parenthesis, a quote, a connective or a semicolon
_DELIMITERS = set(' \t\r\n()"&|~;<')
_EVERY_FACT = re.compile(r"\(\s*get-fact-list(?![^\s()])")
_PLAIN = re.compile(r"[^\s()\"&|~;<?$:=]+")


def _texts(env: clips.Environment) -> Iterator[str]:
    """The text of each rule, function, generic method and message handler, in every module."""
    current = env.current_module
    try:
        for module in env.modules():
            env.current_module = module
            yield from (str(r) for r in env.rules())
            yield from (str(f) for f in env.functions())
            for g in env.generics():
                yield from (str(m) for m in g.methods())
            for c in env.classes():
                yield from (str(h) for h in c.message_handlers())
    finally:
        env.current_module = current


def _closing(text: str, start: int) -> int:
    """The index just past the parenthesis that closes the one at ``start``."""
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i + 1
    return len(text)


def _fields(body: str) -> Iterator[str]:
    """The top-level parenthesised groups of ``body`` (the slots of a pattern)."""
    i = 0
    while i < len(body):
        if body[i] == "(":
            end = _closing(body, i)
            yield body[i + 1:end - 1]
            i = end
        else:
            i += 1


def _pattern_value(text: str, start: int, template: str, slot: str) -> str | None:
    """The constant that the pattern opening at ``start`` gives ``slot``, or None."""
    body = text[start + 1 + len(template):_closing(text, start) - 1]
    for field in _fields(body):
        parts = field.split(None, 1)
        if parts and parts[0] == slot:
            value = parts[1].strip() if len(parts) > 1 else ""
            return value if _PLAIN.fullmatch(value) else None
    return None


def slot_constants(env: clips.Environment, template: str, slot: str) -> frozenset[str] | None:
    """The values of ``template``'s ``slot`` that the constructs of ``env`` can read (see the
    module doc), or None when they may read any."""
    found: set[str] = set()
    word = re.compile(r"(?<![^\s()&|~<])" + re.escape(template) + r"(?![^\s()\"&|~;])")
    for text in _texts(env):
        text = _STRING.sub('""', text)
        if _EVERY_FACT.search(text):
            return None   # any fact at all
        for m in word.finditer(text):
            # the parenthesis before the name, over blanks (never a copy of the text before it:
            # a rule mentioning the template many times made that quadratic)
            at = m.start() - 1
            while at >= 0 and text[at].isspace():
                at -= 1
            if at < 0 or text[at] != "(":
                return None     # a query, a function's argument: any fact may be read
            value = _pattern_value(text, at, template, slot)
            if value is None:
                return None
            found.add(value)
    return frozenset(found)
