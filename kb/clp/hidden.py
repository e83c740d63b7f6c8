"""Construct keywords where CLIPS's load could find them outside the top level
(``KB405``): after a parse error CLIPS's load scans forward for the next ``(``
and construct keyword, even inside the broken construct, in strings and
comments too, and parses and runs what it finds there.

Every scan here is linear in the text.
"""
from __future__ import annotations

import re
from typing import Iterator

from .grammar import CONSTRUCTS, _is_atom
from .reader import _NEWLINES, _TOKEN, top_level_forms

__all__ = ["nested_constructs", "hidden_constructs", "unreadable_constructs"]


def nested_constructs(items: list) -> Iterator[tuple[int, str]]:
    """``(line, keyword)`` of every list below the top level that starts with a construct keyword."""
    stack = [(i, 0) for i in reversed(items) if not _is_atom(i)]
    while stack:
        node, depth = stack.pop()
        sub = node.items
        if depth and sub and _is_atom(sub[0]) and not sub[0].is_string and sub[0].text in CONSTRUCTS:
            yield node.line, sub[0].text
        depth += 1
        for i in reversed(sub):
            if not _is_atom(i):
                stack.append((i, depth))


# A '(' then a construct keyword, with CLIPS's white space or comments between
# them, and the keyword ending where a CLIPS symbol ends. A comment runs to the
# end of its line. The gap between the two is found by :class:`_Gaps` (one
# regular expression over it started again at each '(' walked every comment
# line after it: quadratic in a run of lines like ';(').
_KEYWORD = re.compile(r"(" + "|".join(sorted(CONSTRUCTS, key=len, reverse=True))
                      + r")(?=[ \t\n\r\f\v()\";&|~<]|$)")
_LINE_BREAKS = re.compile(r"[\n\r]")
_BLANKS = re.compile(r"[ \t\f\v]*")
# a '(' that may start a pair: every construct keyword starts with 'd', and
# a line break or a comment may come before it (a cheap filter, in C)
_OPENS = re.compile(r"\([ \t\f\v]*[\n\r;d]")


class _Gaps:
    """Where the white space and comments after a position of ``text`` end,
    each line's answer found once: a line that is blank or a comment only
    (after blanks) ends where the next line's gap ends, so every line on a run
    of such lines shares one answer, kept once found. Linear in the text."""

    def __init__(self, text: str):
        self.text = text
        self.breaks = [m.start() for m in _LINE_BREAKS.finditer(text)]  # each \n and \r
        self.after: dict[int, int] = {}   # line (text after breaks[k-1]) -> where its leading gap ends

    def end(self, at: int, line: int) -> int:
        """Where the gap from ``at`` ends (``at`` on line ``line``: before ``breaks[line]``)."""
        text = self.text
        stop = self.breaks[line] if line < len(self.breaks) else len(text)
        r = _BLANKS.match(text, at, stop).end()
        if r < stop and text[r] != ";":
            return r
        return self._from_line(line + 1)   # the rest of the line is blank or a comment

    def _from_line(self, line: int) -> int:
        """Where the gap that starts at the line break before ``line`` ends."""
        text, breaks = self.text, self.breaks
        walked = []
        while True:
            if line > len(breaks):
                found = len(text)   # the text ends in the gap
                break
            if line in self.after:
                found = self.after[line]
                break
            walked.append(line)
            start = breaks[line - 1] + 1
            stop = breaks[line] if line < len(breaks) else len(text)
            r = _BLANKS.match(text, start, stop).end()
            if r < stop and text[r] != ";":
                found = r
                break
            line += 1
        for k in walked:
            self.after[k] = found
        return found


def _construct_pairs(text: str) -> Iterator[tuple[int, str]]:
    """``(position of the '(', keyword)`` of every '(' + construct keyword in
    ``text`` as raw characters (in strings and comments too); one pair does not
    overlap the one before (a '(' in the gap of a pair is part of that pair)."""
    gaps = _Gaps(text)
    line = 0
    after = 0   # where the last pair ended
    for i in (m.start() for m in _OPENS.finditer(text)):
        if i < after:
            continue
        while line < len(gaps.breaks) and gaps.breaks[line] < i:
            line += 1
        m = _KEYWORD.match(text, gaps.end(i + 1, line))
        if m:
            after = m.end()
            yield i, m.group(1)


def hidden_constructs(text: str) -> Iterator[tuple[int, str]]:
    """``(line, keyword)`` of every ``(`` + construct keyword inside a top-level
    form of ``text`` as raw characters, strings and comments included.

    After a parse error CLIPS's load scans forward for such a pair wherever it
    stands, so one place where the checker and CLIPS's scanner disagree on where
    a string or comment starts would otherwise let CLIPS read, and run, a
    construct the checker took for data. Refusing the pair anywhere inside a
    construct closes that whole class, whatever the disagreement.

    >>> list(hidden_constructs('(defrule r (f $?;(defglobal ?*x* = 1)\n) => )'))
    [(1, 'defglobal')]
    >>> list(hidden_constructs('(deffacts a (b "x")) (defrule r => )'))
    []
    """
    for start, end, line, _head in top_level_forms(text):
        body = text[start + 1:end]
        seen = 0   # lines counted from where the last match was, so the scan stays linear
        for at, keyword in _construct_pairs(body):
            line += body.count("\n", seen, at)
            seen = at
            yield line, keyword


def unreadable_constructs(text: str) -> Iterator[tuple[int, str]]:
    """``(line, keyword)`` of every ``(`` + construct keyword of ``text`` that is
    not the start of a top-level form, for text the reader refuses (a NUL, an
    unterminated string, a ``?`` before a ``;``): each is where CLIPS's error
    recovery would find a construct, read with a tolerant copy of the reader
    (strings, comments and lists as it reads them; what it refuses skipped;
    an unterminated string runs to the end of the text).

    >>> list(unreadable_constructs('(defrule r (a ?;(defglobal ?*x* = 1)\\n) => )\\n(deffacts d)'))
    [(1, 'defglobal')]
    """
    tops: set[int] = set()     # where a top-level list opens
    inside: list[tuple[int, int]] = []   # spans of strings and comments below the top level
    depth = 0
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind == "lp":
            if depth == 0:
                tops.add(m.start())
            depth += 1
        elif kind == "rp":
            depth = max(0, depth - 1)
        elif kind == "badstr":
            if depth:
                inside.append((m.start(), len(text)))
            break
        elif kind in ("str", "comment") and depth:
            inside.append((m.start(), m.end()))
    # One sweep in text order: the spans are sorted and do not overlap, and lines
    # are counted from the last match on, so the scan stays linear in the text.
    span, line, seen = 0, 1, 0
    for at, keyword in _construct_pairs(text):
        while span < len(inside) and inside[span][1] <= at:
            span += 1
        line += len(_NEWLINES.findall(text, seen, at))
        seen = at
        if at in tops and not (span < len(inside) and inside[span][0] <= at):
            continue
        yield line, keyword
