"""The CLIPS reader: tokens and s-expressions exactly as CLIPS 6.4.2's scanner reads them.

Every part of cellsup that looks into CLIPS text reads it here, so that the
safety check, the engine, the shell and the firing recorder agree on where each
string, comment and list starts:

- :func:`tokenize`: the tokens (strict: refuses what CLIPS would misread);
- :func:`read_forms`: the nested :class:`Atom`/:class:`SList` tree of the text;
- :func:`top_level_forms`: the character span, line and head of each top-level form;
- :func:`split_forms` and :func:`open_parens`: the same, tolerant of unfinished
  text, for an interactive shell that reads input line by line;
- :data:`NUMBER`/:data:`INTEGER`: CLIPS's numeric literals.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from sys import intern
from typing import Iterator

__all__ = [
    "Atom", "SList", "ClpSyntaxError", "ClpTooLarge", "MAX_DEPTH", "MAX_TOKENS", "NUMBER", "INTEGER", "tokenize", "read_forms",
    "top_level_forms", "split_forms", "open_parens", "unquote", "base_name", "moved", "string_fact",
    "FACT_STRING_FUNCTIONS",
]

MAX_DEPTH = 200  # deeper nesting than any real program; keeps the walker off Python's recursion limit
#: Tokens one text may hold: each costs some 80 bytes read, so a file of
#: millions of one-letter symbols would take gigabytes before any budget looks
#: (the shipped rules hold some 12,000 in all).
MAX_TOKENS = 2_000_000

#: A CLIPS number (integer or float) as one token's whole text.
NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
#: A CLIPS integer as one token's whole text.
INTEGER = re.compile(r"[+-]?\d+")


_VARIABLE_STARTS = ("?", "$?")


@dataclass(frozen=True, slots=True)
class Atom:
    """A symbol, number, variable, connective or string, with its line."""

    text: str
    line: int
    is_string: bool = False

    @property
    def is_variable(self) -> bool:
        return not self.is_string and self.text.startswith(_VARIABLE_STARTS)

    @property
    def is_symbol(self) -> bool:
        return not self.is_string and not self.text.startswith(_VARIABLE_STARTS)


@dataclass(slots=True)
class SList:
    """A parenthesised list; ``line`` is the line of its ``(``."""

    items: list
    line: int

    @property
    def head(self) -> str | None:
        """The first item's text when it is a plain symbol (the name in call position)."""
        items = self.items   # read for every list the checks walk: kept to one pass
        if items:
            first = items[0]
            if isinstance(first, Atom) and not first.is_string and not first.text.startswith(_VARIABLE_STARTS):
                return first.text
        return None


class ClpSyntaxError(Exception):
    """Text CLIPS cannot read: ``line`` where, ``message`` what."""

    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


class ClpTooLarge(ClpSyntaxError):
    """Text of more than :data:`MAX_TOKENS` tokens (read no further)."""


# One pass over the text, token for token as CLIPS's scanner reads it, so that
# the check and CLIPS agree on where every string, comment and list starts:
# whitespace is C's isspace() set only (a no-break space is part of a symbol in
# CLIPS), and a control character (a delimiter CLIPS reads as an unknown token)
# or a NUL byte (which ends a C string) is refused outright. Strings may span
# lines; a symbol may start with '<' ('<=', '<-') but a '<' inside a symbol
# ends it, as in CLIPS. CLIPS ends a comment at a carriage return as well as at
# a line feed: a comment read up to '\n' only would hide from the check what
# follows a lone '\r'.
_TOKEN = re.compile(
    r"""(?P<nl>\r\n|\n|\r)|(?P<ws>[ \t\f]+)|(?P<comment>;[^\n\r]*)|(?P<lp>\()|(?P<rp>\))"""
    r"""|(?P<str>"[^"\\]*(?:\\.[^"\\]*)*")|(?P<badstr>")|(?P<conn>[&|~])"""
    r"""|(?P<sym>[^\x00-\x20\x7f"();&|~][^\x00-\x20\x7f"();&|~<]*)|(?P<ctrl>.)""",
    re.DOTALL,
)
_NEWLINES = re.compile(r"\r\n|\n|\r")
_BOM = "\ufeff"  # CLIPS skips a UTF-8 byte-order mark at the start of a file


def tokenize(text: str) -> Iterator[tuple[str, str, int]]:
    """The tokens of CLIPS ``text`` as ``(kind, value, line)``, whitespace and comments left out.

    ``kind`` is ``"lp"``/``"rp"`` (a parenthesis), ``"str"`` (a string, quotes and
    escapes as written), ``"conn"`` (``&``, ``|``, ``~``) or ``"sym"`` (any other
    token: symbol, number, variable). Raises :class:`ClpSyntaxError` on a NUL byte,
    an unterminated string, a control character outside a string or a variable
    name CLIPS refuses.

    >>> [v for _, v, _ in tokenize('(a "b c") ; d')]
    ['(', 'a', '"b c"', ')']
    """
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise ClpSyntaxError(line, "NUL byte in the text (CLIPS would end the text there)")
    line = 1
    start = 1 if text.startswith(_BOM) else 0
    for m in _TOKEN.finditer(text, start):
        kind = m.lastgroup
        if kind == "ws" or kind == "comment":
            continue
        if kind == "nl":
            line += 1
            continue
        value = m.group()
        if kind == "lp" or kind == "rp":
            yield kind, value, line
        elif kind == "badstr":
            raise ClpSyntaxError(line, "unterminated string")
        elif kind == "ctrl":
            raise ClpSyntaxError(line, f"control character U+{ord(value):04X} outside a string "
                                       f"(CLIPS reads it as a token of its own)")
        else:
            if kind == "sym" and value in ("?", "$?") and text[m.end():m.end() + 1] in (";", '"'):
                # CLIPS's scanner takes the next character into the variable's name
                # (and refuses it), so it would not start a comment or string there
                raise ClpSyntaxError(line, f"'{text[m.end()]}' right after '{value}': CLIPS reads it as "
                                           f"part of a variable name, not as a comment or string")
            if kind == "sym" and value[0] in "?$":
                name = value[1:] if value[0] == "?" else (value[2:] if value.startswith("$?") else "")
                if name and name[0] != "*" and not (name[0].isalpha() or ord(name[0]) > 127):
                    # CLIPS reads the '?' as a wildcard and refuses what follows
                    raise ClpSyntaxError(line, f"'{name[0]}' is not valid as the first character of a "
                                               f"variable name ({value})")
            yield kind, value, line
            if kind == "str":
                line += len(_NEWLINES.findall(value))


def read_forms(text: str, limit: int | None = None) -> list:
    """Read CLIPS text into top-level :class:`Atom`/:class:`SList` items.

    Raises :class:`ClpSyntaxError` (line, message) on an unterminated string,
    an unbalanced parenthesis, nesting deeper than :data:`MAX_DEPTH` or more
    than ``limit`` (:data:`MAX_TOKENS`) tokens.

    >>> [x.head for x in read_forms('(deffacts a (b "c)")) ; (d\\n(e)')]
    ['deffacts', 'e']
    """
    limit = MAX_TOKENS if limit is None else limit   # looked up at each call
    top: list = []
    stack: list[SList] = []
    cur = top   # the items of the innermost open list
    for count, (kind, value, line) in enumerate(tokenize(text)):
        if count >= limit:
            raise ClpTooLarge(line, f"more than {limit:,} tokens in one text (split it into smaller files)")
        if kind == "sym" or kind == "conn":
            # one copy of each name or number however often it stands (a long
            # file repeats a few); strings are kept as they are
            cur.append(Atom(intern(value), line))
        elif kind == "lp":
            if len(stack) >= MAX_DEPTH:
                raise ClpSyntaxError(line, f"parentheses nested deeper than {MAX_DEPTH}")
            lst = SList([], line)
            cur.append(lst)
            stack.append(lst)
            cur = lst.items
        elif kind == "rp":
            if not stack:
                raise ClpSyntaxError(line, "unexpected ')' with no matching '('")
            stack.pop()
            cur = stack[-1].items if stack else top
        else:
            cur.append(Atom(value, line, True))
    if stack:
        raise ClpSyntaxError(stack[0].line, "'(' opened here is never closed"
                             + (f" (innermost open at line {stack[-1].line})" if len(stack) > 1 else ""))
    return top


def top_level_forms(text: str) -> list[tuple[int, int, int, str | None]]:
    """``(start, end, line, head)`` of each top-level item of readable ``text``:
    its character span, its first line and, for a list, its head symbol (else
    None). The engine hands CLIPS the checked constructs one at a time with these.

    >>> top_level_forms('; c\\n(deffacts a (b))\\n(defrule r => )')
    [(4, 20, 2, 'deffacts'), (21, 36, 3, 'defrule')]
    """
    out: list[tuple[int, int, int, str | None]] = []
    depth, start, sline, head, want_head = 0, 0, 1, None, False
    line = 1
    pos = 1 if text.startswith(_BOM) else 0
    for m in _TOKEN.finditer(text, pos):
        kind = m.lastgroup
        if kind == "nl":
            line += 1
            continue
        if kind in ("ws", "comment"):
            continue
        if kind in ("badstr", "ctrl"):
            raise ClpSyntaxError(line, "text the check refuses")
        if kind == "lp":
            if depth == 0:
                start, sline, head, want_head = m.start(), line, None, True
            elif want_head:
                want_head = False
            depth += 1
        elif kind == "rp":
            depth -= 1
            want_head = False
            if depth < 0:
                raise ClpSyntaxError(line, "unexpected ')' with no matching '('")
            if depth == 0:
                out.append((start, m.end(), sline, head))
        else:
            if want_head and depth == 1 and kind == "sym":
                head = m.group()
            want_head = False
            if depth == 0:
                out.append((m.start(), m.end(), line, None))
        if kind == "str":
            line += len(_NEWLINES.findall(m.group()))
    return out


def split_forms(text: str) -> list[tuple[int, str]]:
    """``(offset, form)`` of each complete top-level list or bare token of
    ``text``, tolerant of what is unfinished or unreadable (the checks report
    that when the form runs): an unterminated string runs to the end, an
    unclosed list is left out, and so are strings and comments at top level.

    >>> split_forms('(a "b)") x "s" (c')
    [(0, '(a "b)")'), (9, 'x')]
    """
    forms: list[tuple[int, str]] = []
    depth, start = 0, None
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind in ("nl", "ws", "comment", "str"):
            continue
        if kind == "badstr":
            break  # an unterminated string: the rest of the text is in it
        if kind == "lp":
            if depth == 0:
                start = m.start()
            depth += 1
        elif kind == "rp":
            depth -= 1
            if depth == 0 and start is not None:
                forms.append((start, text[start:m.end()]))
                start = None
        elif depth == 0:
            forms.append((m.start(), m.group()))
    return forms


def open_parens(text: str) -> int:
    """Parentheses ``text`` leaves open (strings and comments skipped; an
    unterminated string runs to the end).

    >>> open_parens('(a "(" ; (\\n (b'), open_parens('(a))')
    (2, -1)
    """
    depth = 0
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind == "lp":
            depth += 1
        elif kind == "rp":
            depth -= 1
        elif kind == "badstr":
            break
    return depth


def unquote(literal: str) -> str:
    """The value of a CLIPS string token: quotes off, each backslash escape resolved."""
    return re.sub(r"\\(.)", r"\1", literal[1:-1], flags=re.DOTALL)


def base_name(name: str) -> str:
    """``name`` without its module: ``MAIN::f`` -> ``f``."""
    return name.rsplit("::", 1)[-1] if "::" in name else name


def moved(node, lines: int):
    """``node`` with every line number shifted by ``lines`` (text read out of a string)."""
    if isinstance(node, Atom):
        return Atom(node.text, node.line + lines, node.is_string)
    return SList([moved(i, lines) for i in node.items], node.line + lines)


#: functions whose one string argument CLIPS reads as a fact and asserts
FACT_STRING_FUNCTIONS = frozenset({"assert-string", "str-assert"})


def string_fact(literal: Atom) -> tuple[SList | None, str]:
    """The fact CLIPS reads out of the string ``literal`` given to
    ``assert-string`` or ``str-assert``, with the lines of the file (the
    string's first line is the literal's); ``(None, why)`` when it holds no
    one fact. Bounded as :func:`read_forms` is (a string nests no deeper
    than :data:`MAX_DEPTH` either)."""
    try:
        inner = read_forms(unquote(literal.text))
    except ClpSyntaxError as exc:
        return None, exc.message
    if len(inner) != 1 or not isinstance(inner[0], SList):
        return None, "it must hold one fact"
    return moved(inner[0], literal.line - 1), ""
