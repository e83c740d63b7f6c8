"""YAML with line numbers, and a small schema checker built on it.

Every cellsup loader must report problems as ``path:line: [CODE] message``.
PyYAML's plain ``safe_load`` throws the line numbers away, so this module
composes the document into PyYAML nodes (which carry marks) and wraps them in
:class:`Node` objects that keep the 1-based line of every value and every
mapping key.

Reading
-------
:func:`load_yaml` (a file) and :func:`parse_yaml` (a string) return the
document's root :class:`Node`. A node is one of three kinds:

- ``"mapping"``: ``node[key]`` gives the value node, ``node.key_line(key)`` the
  line of the key itself, ``node.keys()``/``items()``/``in`` work as on a dict.
  Keys are always the key's source text (so ``no:`` is the key ``"no"``, not
  ``False``). Duplicate keys are an error (``<prefix>04``).
- ``"sequence"``: indexing, ``len`` and iteration give item nodes.
- ``"scalar"``: ``node.value`` is the YAML 1.1 value PyYAML's safe loader
  would give (``int``, ``float``, ``bool``, ``None``, ``str``, dates);
  ``node.text`` is the scalar's source text, for fields that must be read as
  text whatever they look like (``value: false`` in a sensor reading).

``node.plain()`` turns a subtree into ordinary Python data. Syntax errors raise
:class:`~kb.errors.KBError` (or the ``error`` class given) with the parser's
line and code ``<prefix>00``; so does a document nested deeper than
:data:`MAX_DEPTH` or expanding, aliases counted at each use, to more than
:data:`MAX_NODES` values.

Checking
--------
:class:`Checker` collects diagnostics instead of stopping at the first one, so
a user sees every problem of a file in one run. Codes are ``code_prefix`` plus
a fixed two-digit suffix, so the cell (``CM1``) and plan (``PL1``) loaders get
the same meanings under their own prefix:

====== ==============================================================
suffix meaning
====== ==============================================================
``00`` YAML syntax error (raised by :func:`load_yaml`)
``01`` wrong type (expected a mapping, a list, a string, a number ...)
``02`` missing required key
``03`` unknown key
``04`` duplicate key (raised by :func:`load_yaml`)
``05`` value not allowed (not one of the choices, out of range, empty)
====== ==============================================================

>>> doc = parse_yaml('''
... collision:
...   parent: execution-failure
...   levle: 2
... ''', "taxonomy.yaml")
>>> node = doc["collision"]
>>> node.line, node["parent"].text
(3, 'execution-failure')
>>> chk = Checker()
>>> chk.mapping(node, required=("parent", "level"), optional=("description",), what="node 'collision'")
True
>>> for d in chk.diagnostics: print(d)
taxonomy.yaml:3: [KB102] node 'collision': missing required key 'level'
taxonomy.yaml:4: [KB103] node 'collision': unknown key 'levle' (expected one of: description, level, parent)
"""
from __future__ import annotations

import logging
import math
import os
import re
from pathlib import Path
from typing import Any, Iterable, Iterator, Sequence

import yaml

from .errors import Diagnostic, InputError, KBError
from .fileio import read_once

__all__ = ["Node", "load_yaml", "parse_yaml", "Checker", "sort_diagnostics"]

log = logging.getLogger(__name__)

SYNTAX, WRONG_TYPE, MISSING, UNKNOWN, DUPLICATE, BAD_VALUE = "00", "01", "02", "03", "04", "05"


class Node:
    """One YAML value with the file and 1-based line it came from.

    >>> n = parse_yaml("a: [1, two]\\n", "x.yaml")
    >>> n.kind, n["a"].kind, n["a"][1].value, n["a"][1].line
    ('mapping', 'sequence', 'two', 1)
    >>> n.plain()
    {'a': [1, 'two']}
    """

    __slots__ = ("kind", "value", "text", "path", "line", "_key_lines", "pairs")

    def __init__(self, kind: str, value: Any, path: str, line: int, text: str | None = None,
                 key_lines: dict[str, int] | None = None, pairs: Sequence | None = None) -> None:
        self.kind = kind
        self.value = value
        self.text = text
        self.path = path
        self.line = line
        self._key_lines = key_lines or {}
        #: A mapping's ``(key node, value node)`` in file order, repeated and
        #: non-text keys included: only in documents read by :func:`kb.yamlpairs.parse_yaml_pairs`.
        self.pairs: Sequence[tuple[Node, Node]] = pairs or ()   # shared (): no list per KB node

    # -- kind tests -------------------------------------------------------
    @property
    def is_mapping(self) -> bool:
        return self.kind == "mapping"

    @property
    def is_sequence(self) -> bool:
        return self.kind == "sequence"

    @property
    def is_scalar(self) -> bool:
        return self.kind == "scalar"

    @property
    def is_null(self) -> bool:
        return self.kind == "scalar" and self.value is None

    @property
    def scalar(self) -> Any:
        """A scalar's value; ``None`` for a mapping or a list."""
        return self.value if self.kind == "scalar" else None

    # -- container protocol -------------------------------------------------
    def __getitem__(self, key):
        if self.kind == "scalar":
            raise TypeError(f"{self.where}: a scalar has no items")
        return self.value[key]

    def get(self, key: str, default: Any = None) -> Any:
        if self.kind != "mapping":
            return default
        return self.value.get(key, default)

    def __contains__(self, key) -> bool:
        return self.kind == "mapping" and key in self.value

    def __iter__(self) -> Iterator:
        if self.kind == "scalar":
            raise TypeError(f"{self.where}: a scalar is not iterable")
        return iter(self.value)

    def __len__(self) -> int:
        return 0 if self.kind == "scalar" else len(self.value)

    def keys(self):
        return self.value.keys() if self.kind == "mapping" else {}.keys()

    def items(self):
        return self.value.items() if self.kind == "mapping" else {}.items()

    def key_line(self, key: str) -> int:
        """Line of ``key`` in this mapping (the mapping's line if absent)."""
        return self._key_lines.get(key, self.line)

    @property
    def where(self) -> str:
        return f"{self.path}:{self.line}"

    def plain(self) -> Any:
        """This subtree as plain dicts, lists and scalars."""
        if self.kind == "mapping":
            return {k: v.plain() for k, v in self.value.items()}
        if self.kind == "sequence":
            return [v.plain() for v in self.value]
        return self.value

    def __repr__(self) -> str:
        shown = self.text if self.kind == "scalar" else f"{len(self)} items"
        return f"<Node {self.kind} {shown!r} at {self.where}>"


# libyaml's parser, when PyYAML was built with it, composes ten times faster
# and gives the same node marks.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

#: Limits on what a document may expand to. Aliases let a few lines stand for
#: billions of nodes ("billion laughs"), and deep nesting would exhaust Python's
#: recursion; no KB, cell model or plan comes near either.
MAX_DEPTH = 100
MAX_NODES = 200_000
#: A file larger than this is refused unread (the built-in KB is ~100 kB; a
#: link to /dev/zero or a runaway export would otherwise fill the memory).
MAX_BYTES = 32 * 2**20

# What the YAML reader refuses (YAML 1.1 printable set, as PyYAML's reader has it), and what
# double-quoted escapes (\e, \x9b, \u202e) still write: controls, bidi overrides and marks.
_ESCAPED_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]")
_NON_PRINTABLE = re.compile("[^\x09\x0A\x0D\x20-\x7E\x85\xA0-\uD7FF\uE000-\uFFFD\U00010000-\U0010FFFF]")


def _check_size(root: yaml.Node, path: str, prefix: str, error: type) -> None:
    """Refuse a document deeper than MAX_DEPTH, expanding (aliases counted at every use) to more
    than MAX_NODES nodes, or whose quoted escapes write a control character (the first line is
    named). Iterative and bounded by MAX_NODES, so it also ends on recursive aliases."""
    stack = [(root, 1)]
    seen = 0
    first = (10**9, 0)  # the first (line, character) where an escape writes a control character
    while stack:
        node, depth = stack.pop()
        seen += 1
        line = node.start_mark.line + 1
        if depth > MAX_DEPTH:
            raise error(f"YAML nested deeper than {MAX_DEPTH} levels", path=path, line=line,
                        code=prefix + SYNTAX)
        if seen > MAX_NODES:
            raise error(f"YAML document expands to more than {MAX_NODES} values (aliases?)",
                        path=path, line=line, code=prefix + SYNTAX)
        if isinstance(node, yaml.SequenceNode):
            stack.extend((n, depth + 1) for n in node.value)
        elif isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                stack.append((k, depth + 1))
                stack.append((v, depth + 1))
        elif isinstance(node, yaml.ScalarNode) and (bad := _ESCAPED_CONTROL.search(node.value)):
            first = min(first, (line, ord(bad.group())))
    if first[0] < 10**9:
        raise error(f"a quoted escape writes the control character U+{first[1]:04X}: "
                    "no value of a cellsup file may hold one", path=path, line=first[0], code=prefix + SYNTAX)


class _Constructor(yaml.constructor.SafeConstructor):
    """Constructs scalar values only; containers are wrapped by :func:`_wrap`."""


def _scalar_value(node: yaml.ScalarNode) -> Any:
    """A raw scalar's value as ``safe_load`` gives it; an unknown tag (``!!python/...``) gives its text."""
    # A fresh constructor per scalar: one that failed keeps the node in its
    # recursion guard and would refuse it at its next use (an alias).
    # A bad explicit tag (``!!int abc``, ``!!bool x``) fails in the constructor's
    # own conversion (ValueError, IndexError ...), not as a YAMLError.
    try:
        return yaml.constructor.SafeConstructor().construct_object(node)
    except (yaml.YAMLError, ValueError, LookupError, AttributeError, TypeError, OverflowError):
        return node.value


def _wrap(node: yaml.Node, path: str, ctor: _Constructor, prefix: str, error: type) -> Node:
    line = node.start_mark.line + 1
    if isinstance(node, yaml.ScalarNode):
        try:
            value = ctor.construct_object(node)
        except (ValueError, LookupError, AttributeError, TypeError, OverflowError):
            # a bad explicit tag (``!!int abc``) fails in the conversion itself
            raise error(f"'{node.value}' is not a valid {node.tag.rpartition(':')[2]}", path=path, line=line,
                        code=prefix + WRONG_TYPE) from None
        return Node("scalar", value, path, line, text=node.value)
    if isinstance(node, yaml.SequenceNode):
        return Node("sequence", [_wrap(n, path, ctor, prefix, error) for n in node.value], path, line)
    if isinstance(node, yaml.MappingNode):
        ctor.flatten_mapping(node)  # resolves "<<" merge keys the way safe_load does
        value: dict[str, Node] = {}
        key_lines: dict[str, int] = {}
        problems: list[Diagnostic] = []
        for knode, vnode in node.value:
            kline = knode.start_mark.line + 1
            if not isinstance(knode, yaml.ScalarNode):
                problems.append(Diagnostic(path, kline, prefix + WRONG_TYPE, "mapping keys must be plain scalars"))
                continue
            key = knode.value
            if key in value:
                problems.append(Diagnostic(
                    path, kline, prefix + DUPLICATE,
                    f"duplicate key '{key}' (first at line {key_lines[key]})"))
                continue
            key_lines[key] = kline
            value[key] = _wrap(vnode, path, ctor, prefix, error)
        if problems:
            raise error(diagnostics=problems)
        return Node("mapping", value, path, line, key_lines=key_lines)
    raise error(f"unsupported YAML node {type(node).__name__}", path=path, line=line, code=prefix + SYNTAX)


def parse_yaml(text: str, path: str | os.PathLike = "<string>", *, code_prefix: str = "KB1",
               error: type[InputError] = KBError) -> Node:
    """Parse YAML ``text``; ``path`` is only used in node locations and messages.

    Raises ``error`` (default :class:`KBError`) with code ``<prefix>00`` and the
    parser's line on a syntax error, ``<prefix>04`` on a duplicate key.

    >>> parse_yaml("a: [1, 2", "bad.yaml")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    kb.errors.KBError: bad.yaml:1: [KB100] YAML syntax error: ... (while parsing a flow sequence at line 1)
    """
    spath = str(path)
    try:
        root = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        if line is not None:
            # a problem found at the end of the stream is reported past the
            # last line; point at the last line that exists instead
            line = max(1, min(line, text.count("\n") + (0 if text.endswith("\n") else 1)))
        problem = exc.problem or str(exc)
        if exc.context and exc.context_mark is not None and exc.context_mark is not mark:
            problem += f" ({exc.context} at line {exc.context_mark.line + 1})"
        raise error(f"YAML syntax error: {problem}", path=spath, line=line, code=code_prefix + SYNTAX) from None
    except yaml.YAMLError as exc:  # e.g. reader errors on control characters
        # The reader's message ends in a second line with an offset (bytes under
        # libyaml, characters otherwise): give the line of the character instead.
        bad = _NON_PRINTABLE.search(text)
        problem = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        line = text.count("\n", 0, bad.start()) + 1 if bad else None
        raise error(f"YAML syntax error: {problem}", path=spath, line=line, code=code_prefix + SYNTAX) from None
    if root is None:
        return Node("scalar", None, spath, 1, text="")
    _check_size(root, spath, code_prefix, error)
    try:
        return _wrap(root, spath, _Constructor(), code_prefix, error)
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise error(f"YAML error: {exc.problem}", path=spath, line=mark.line + 1 if mark else None,
                    code=code_prefix + SYNTAX) from None


def load_yaml(path: str | os.PathLike, *, code_prefix: str = "KB1", error: type[InputError] = KBError,
              inside: str | os.PathLike | None = None) -> Node:
    """Read and parse the YAML file at ``path`` (see :func:`parse_yaml`).

    An unreadable file or one that is not UTF-8 text is reported the same way,
    with line ``None``. The file is opened once, without blocking, and what
    was opened is checked on its descriptor: a regular file, no larger than
    :data:`MAX_BYTES` (read no further). ``inside``: the KB folder it must lie
    in, through whatever links, with one name only (a file swapped for a link
    or a FIFO between a check of the path and the read is caught here).
    """
    p = Path(path)
    where = dict(path=str(p), code=code_prefix + SYNTAX)
    try:
        data = read_once(p, MAX_BYTES, error, where, inside=inside)
    except OSError as exc:
        raise error(f"cannot read file: {exc.strerror or exc}", **where) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"not UTF-8 text: {exc.reason}", path=str(p), line=data.count(b"\n", 0, exc.start) + 1,
                    code=code_prefix + SYNTAX) from None
    return parse_yaml(text, p, code_prefix=code_prefix, error=error)


_TYPE_NAMES = {"mapping": "a mapping", "sequence": "a list", "scalar": "a single value"}


def _describe(node: Node) -> str:
    if node.kind != "scalar":
        return _TYPE_NAMES[node.kind]
    if node.value is None:
        return "nothing (null)"
    return f"{type(node.value).__name__} {node.text!r}"


class Checker:
    """Collects schema diagnostics for one or more YAML files.

    Each ``expect``-style method checks one node, records a diagnostic with the
    node's file and line when it does not fit, and returns the checked value
    (or ``None``/``False`` when it did not fit) so that a loader can go on and
    find the next problem.

    >>> doc = parse_yaml("weight: high\\nsupports: [gripper-state=open]\\n", "c.yaml")
    >>> chk = Checker()
    >>> chk.number(doc["weight"], "link weight", low=0, high=1) is None
    True
    >>> chk.str_list(doc["supports"], "supports")
    ['gripper-state=open']
    >>> print(chk.diagnostics[0])
    c.yaml:1: [KB101] link weight: expected a number, got str 'high'
    """

    def __init__(self, code_prefix: str = "KB1") -> None:
        self.code_prefix = code_prefix
        self.diagnostics: list[Diagnostic] = []

    # -- recording ----------------------------------------------------------
    def report(self, path: str, line: int | None, code: str, message: str) -> None:
        """Record a diagnostic with a full code (e.g. ``KB201``)."""
        self.diagnostics.append(Diagnostic(str(path), line, code, message))

    def at(self, node: Node, code: str, message: str) -> None:
        """Record ``message`` with the full ``code`` at ``node``'s file and line."""
        self.report(node.path, node.line, code, message)

    def error(self, node: Node, suffix: str, message: str, line: int | None = None) -> None:
        """Record ``message`` at ``node`` with code ``code_prefix + suffix``."""
        self.report(node.path, node.line if line is None else line, self.code_prefix + suffix, message)

    def raise_if_any(self, error: type[InputError] = KBError) -> None:
        """Raise ``error`` holding every diagnostic recorded, sorted by file and line."""
        if self.diagnostics:
            raise error(diagnostics=sorted(self.diagnostics, key=_sort_key))

    def __bool__(self) -> bool:  # "if chk:" reads as "if problems were found"
        return bool(self.diagnostics)

    # -- checks ---------------------------------------------------------------
    def mapping(self, node: Node, *, required: Iterable[str] = (), optional: Iterable[str] = (),
                what: str = "value", open_keys: bool = False) -> bool:
        """Check that ``node`` is a mapping with the ``required`` keys and no keys
        outside ``required`` + ``optional`` (unless ``open_keys``)."""
        if not node.is_mapping:
            self.error(node, WRONG_TYPE, f"{what}: expected a mapping, got {_describe(node)}")
            return False
        required = tuple(required)
        for key in required:
            if key not in node:
                self.error(node, MISSING, f"{what}: missing required key '{key}'")
        if not open_keys:
            known = set(required) | set(optional)
            for key in node.keys():
                if key not in known:
                    self.error(node, UNKNOWN,
                               f"{what}: unknown key '{key}' (expected one of: {', '.join(sorted(known))})",
                               line=node.key_line(key))
        return True

    def sequence(self, node: Node, what: str = "value", *, allow_null: bool = True) -> list[Node] | None:
        """Items of a list node; ``null`` counts as an empty list when ``allow_null``."""
        if allow_null and node.is_null:
            return []
        if not node.is_sequence:
            self.error(node, WRONG_TYPE, f"{what}: expected a list, got {_describe(node)}")
            return None
        return list(node)

    def str(self, node: Node, what: str = "value", *, choices: Iterable[str] | None = None,
            nonempty: bool = True) -> str | None:
        """A scalar read as text (numbers and booleans keep their source text)."""
        if not node.is_scalar or node.value is None:
            self.error(node, WRONG_TYPE, f"{what}: expected a string, got {_describe(node)}")
            return None
        text = node.text if not isinstance(node.value, str) else node.value
        if nonempty and not text.strip():
            self.error(node, BAD_VALUE, f"{what}: must not be empty")
            return None
        if choices is not None:
            options = list(choices)
            if text not in options:
                self.error(node, BAD_VALUE, f"{what}: '{text}' is not one of: {', '.join(options)}")
                return None
        return text

    def str_list(self, node: Node, what: str = "value", *, choices: Iterable[str] | None = None,
                 unique: bool = False) -> list[str] | None:
        """A list of strings (a single string is not accepted: say ``[x]``)."""
        items = self.sequence(node, what)
        if items is None:
            return None
        out: list[str] = []
        options = list(choices) if choices is not None else None
        for item in items:
            s = self.str(item, f"{what} item", choices=options)
            if s is None:
                continue
            if unique and s in out:
                self.error(item, BAD_VALUE, f"{what}: '{s}' listed twice")
                continue
            out.append(s)
        return out

    def number(self, node: Node, what: str = "value", *, low: float | None = None,
               high: float | None = None, integer: bool = False) -> float | int | None:
        """An int or float (not a bool), optionally within ``[low, high]``."""
        v = node.value if node.is_scalar else None
        ok_types = (int,) if integer else (int, float)
        if isinstance(v, bool) or not isinstance(v, ok_types):
            self.error(node, WRONG_TYPE, f"{what}: expected {'an integer' if integer else 'a number'}, "
                                         f"got {_describe(node)}")
            return None
        if isinstance(v, float) and math.isnan(v):  # .nan passes every range test
            self.error(node, BAD_VALUE, f"{what}: expected a number, got .nan")
            return None
        if (low is not None and v < low) or (high is not None and v > high):
            rng = f"[{'-inf' if low is None else low}, {'inf' if high is None else high}]"
            self.error(node, BAD_VALUE, f"{what}: {v} is outside {rng}")
            return None
        return v

    def boolean(self, node: Node, what: str = "value") -> bool | None:
        if not (node.is_scalar and isinstance(node.value, bool)):
            self.error(node, WRONG_TYPE, f"{what}: expected true or false, got {_describe(node)}")
            return None
        return node.value


def _sort_key(d: Diagnostic):
    return (d.path, d.line if d.line is not None else -1, d.code, d.message)


def sort_diagnostics(diags: Sequence[Diagnostic]) -> list[Diagnostic]:
    """Diagnostics by file, then line (unknown line first), then code."""
    return sorted(diags, key=_sort_key)
