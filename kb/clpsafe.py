"""Static safety check of CLIPS text, run before any text reaches CLIPS.

CLIPS cannot switch off ``system``, ``open``, ``remove``, ``eval``, ``build``,
``load`` and their friends, and a ``defglobal`` value, a slot ``default``, a
``(test ...)`` CE or a ``:``/``=`` constraint may call them while a file is
being loaded or a fact asserted. So the text is parsed here (strings with
escapes, ``;`` comments, nested parentheses, ``?var``/``$?var``, the ``&``,
``|``, ``~`` connectives and ``:``/``=`` constraints), the constructs are walked,
and every **call position** must name

- a function of :data:`SAFE_FUNCTIONS` (side-effect-free CLIPS functions, the
  fact and instance functions rules need, ``printout``/``format``),
- a name in ``allowed`` (the Python functions the engine registers), or
- a deffunction, defgeneric or defmethod of the text itself or of
  ``deffunctions`` (those defined by the other files of the KB).

Call positions are: rule actions, ``test`` CEs, ``:`` and ``=`` constraints in
patterns, ``salience`` expressions, deffunction/defmethod/defmessage-handler
bodies and method parameter queries, defglobal values, ``default`` and
``default-dynamic`` of template and class slots, values in ``deffacts``,
``definstances`` and asserted facts, and top-level expressions. Patterns are
not calls: a template named ``remove-viewpoint``, a fact ``(open door)`` in a
pattern or a ``deffacts``, a slot named ``load`` in a pattern or a ``modify``
are data (in an asserted fact, see below).

Decisions (documented because they are policy, not syntax):

- ``eval``, ``build``, ``funcall``, ``expand$``, ``python-function``, ``call``
  and ``new`` are refused whatever their argument: a string built with
  ``str-cat`` can name anything. ``sort`` is allowed only when its first
  argument is a literal name of an allowed function (it calls that function).
- Files and processes: ``system``, ``open``, ``close``, ``with-open-file``,
  ``remove``, ``rename``, ``chdir``, ``fetch``/``toss``/``print-region``,
  ``load*``/``batch*``/``bload``/``bsave``, ``save*``/``load-facts``/
  ``load-instances``, ``dribble-on``/``dribble-off``, ``constructs-to-c`` are
  refused. ``read``, ``readline``, ``read-number`` and ``get-char`` may read
  the terminal only (no argument, ``t`` or ``stdin``): with ``open`` refused
  there is no file to read from. (Under ``cellsup run`` a rule that waits on
  the terminal is a run that does not end: its time budget stops it.)
- The engine's life cycle and what the supervisor relies on belong to the
  engine: ``exit``, ``clear``, ``reset``, ``run``, ``undef*``,
  ``watch``/``unwatch`` (the firing records use the trace), breakpoints,
  profiling and ``set-locale`` (the whole process's) are refused. Settings
  that change only this engine's behaviour (``set-strategy``,
  ``set-fact-duplication``, ``set-salience-evaluation``, ...) are allowed.
- ``random`` takes literal bounds less than 2**62 apart (a wider range kills
  the process with SIGFPE); a literal ``loop-for-count`` runs at most
  :data:`MAX_LITERAL_LOOP` times; what CLIPS evaluates while loading may not
  loop.
- Construct keywords opening a list inside another construct (``KB405``) and
  constructs CLIPS's grammar refuses (``KB406``) never reach CLIPS: its load
  recovers from a parse error by reading on for the next construct keyword,
  even inside the broken construct (see :mod:`kb.clpgrammar`).
- ``printout``, ``print``, ``println`` and ``format`` are allowed to any
  logical name: since ``open`` and ``dribble-on`` are refused, no logical name
  can lead to a file, and the engine captures ``t``/``stdout`` through its
  router.
- What CLIPS evaluates while it loads a file (defglobal values, static
  ``default`` facets, ``salience``) may not change facts or instances, send
  messages or call the KB's own functions (``KB404``): at that point CLIPS
  has not read the whole KB, so a fact's template may not exist yet, and a
  pattern's ``test`` or a handler would run in the middle of the load. Rules,
  deffacts and definstances run only after a load: the check relies on no
  one resetting an environment whose load failed (the engine never does; a
  definition CLIPS refused, in another file too, can leave a name an ordered
  fact).
- A nested list inside an asserted ordered fact is a function call in CLIPS,
  inside a template fact it is a slot. CLIPS decides when it reads the fact:
  a template defined further down, in another file (which may load later, or
  not at all: a file with templates of its own loads without the built-in
  rules) or in a module the current one does not see makes an ordered fact.
  So a nested list is a slot for sure only when its template is defined
  earlier in the same text and module (modules followed through
  ``defmodule`` and ``B::name``; a module the text does not define may not
  exist); otherwise a head that is a refused CLIPS function is refused (the
  message says to define the template first or rename the slot), and any
  other head is read both ways.
- ``assert-string``/``str-assert`` parse a string as a fact and call the
  functions in it: the string must be a literal, checked as the fact it holds.
- ``format`` writes numeric fields into a fixed buffer in CLIPS 6.4.2 and
  corrupts memory past ~250 characters (``%400d``, ``%f`` of 1e230): its
  control string must be a literal with widths and precisions up to 99, and
  ``%f`` (whose length the value sets) is refused in favour of ``%e``/``%g``.
- The text is read as CLIPS reads it: a comment ends at ``\r`` as well as at
  ``\n``; a byte-order mark at the start is skipped.

Codes: ``KB301`` syntax (unterminated string, unbalanced parentheses, text
outside a construct, malformed construct, nesting too deep); ``KB401`` a call
to a refused function (the message says why); ``KB402`` a call to a function
that is neither safe, registered nor defined in the KB; ``KB403`` a construct
that defines a function under a refused name; ``KB404`` a call, in what CLIPS
evaluates while loading, to a function that changes facts or instances, sends
a message or is defined in the KB, or loops; ``KB405`` a construct keyword
opening a nested list; ``KB406`` a construct CLIPS's grammar refuses.

>>> for d in check_clp('(defrule r (x) => (system "rm -rf /"))', "r.clp"): print(d)
r.clp:1: [KB401] unsafe call to 'system' (runs a shell command) in rule 'r' action
>>> check_clp('(deftemplate remove-viewpoint (slot load))\\n(deffacts f (open door))', "ok.clp")
[]
"""
from __future__ import annotations

import logging
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.resources import files
from pathlib import Path
from typing import Iterable, Iterator, Mapping

from .clpgrammar import CONSTRUCTS, grammar_problems, nested_constructs
from .errors import Diagnostic, UnsafeRuleError

__all__ = [
    "SAFE_FUNCTIONS", "REFUSED_FUNCTIONS", "CLIPS_FUNCTIONS", "Atom", "SList", "parse_clp",
    "check_clp", "assert_safe", "ClpDefinitions", "scan_definitions",
]

log = logging.getLogger(__name__)

MAX_LITERAL_LOOP = 10_000_000  # literal loop-for-count iterations allowed
_INT = re.compile(r"[+-]?\d+")
MAX_DEPTH = 200  # deeper nesting than any real program; keeps the walker off Python's recursion limit

# ---------------------------------------------------------------------------- policy
_SAFE = """
+ - * / ** div abs float integer max min mod round sqrt exp log log10 pi
sin cos tan sec csc cot asin acos atan atan2 asec acsc acot
sinh cosh tanh sech csch coth asinh acosh atanh asech acsch acoth
deg-grad deg-rad grad-deg rad-deg
= <> != > >= < <= eq neq and or not
numberp floatp integerp lexemep stringp symbolp evenp oddp multifieldp pointerp
external-addressp fact-addressp instance-addressp instance-namep instancep
bind if while loop-for-count progn progn$ foreach switch return break halt try void
create$ nth$ member$ subsetp delete$ delete-member$ replace$ replace-member$ insert$
explode$ implode$ subseq$ first$ rest$ length$ union$ intersection$ difference$
str-cat sym-cat sub-string str-index str-length str-byte-length str-compare str-replace
upcase lowcase string-to-field symbol-to-instance-name instance-name-to-symbol
format print println printout
gensym gensym* setgen random seed time local-time gm-time timer timetag type
get-error set-error clear-error
assert assert-string str-assert retract modify duplicate
fact-index fact-index-to-fact fact-relation fact-slot-names fact-slot-value fact-existp
get-fact-list ppfact facts agenda matches dependencies dependents
any-factp find-fact find-all-facts do-for-fact do-for-all-facts delayed-do-for-all-facts
deftemplate-slot-allowed-values deftemplate-slot-cardinality deftemplate-slot-default-value
deftemplate-slot-defaultp deftemplate-slot-existp deftemplate-slot-facet-existp
deftemplate-slot-facet-value deftemplate-slot-multip deftemplate-slot-names
deftemplate-slot-range deftemplate-slot-singlep deftemplate-slot-types
focus pop-focus clear-focus-stack get-focus get-focus-stack list-focus-stack refresh refresh-agenda
get-current-module get-strategy get-salience-evaluation get-fact-duplication
get-dynamic-constraint-checking get-sequence-operator-recognition get-reset-globals
get-class-defaults-mode get-beta-memory-resizing get-watch-item get-profile-percent-threshold
get-function-list get-function-restrictions get-method-restrictions operating-system
mem-used mem-requests options apropos profile-info show-defglobals show-breaks
get-defclass-list get-deffacts-list get-deffunction-list get-defgeneric-list get-defglobal-list
get-definstances-list get-defmessage-handler-list get-defmethod-list get-defmodule-list
get-defrule-list get-deftemplate-list
defclass-module deffacts-module deffunction-module defgeneric-module defglobal-module
definstances-module defrule-module deftemplate-module
list-defclasses list-deffacts list-deffunctions list-defgenerics list-defglobals
list-definstances list-defmessage-handlers list-defmethods list-defmodules list-defrules
list-deftemplates ppdefclass ppdeffacts ppdeffunction ppdefgeneric ppdefglobal
ppdefinstances ppdefmessage-handler ppdefmethod ppdefmodule ppdefrule ppdeftemplate
make-instance active-make-instance initialize-instance active-initialize-instance init-slots
unmake-instance delete-instance send instance-address instance-name instance-existp instances
ppinstance modify-instance active-modify-instance message-modify-instance
active-message-modify-instance duplicate-instance active-duplicate-instance
message-duplicate-instance active-message-duplicate-instance
any-instancep find-instance find-all-instances do-for-instance do-for-all-instances
delayed-do-for-all-instances object-pattern-match-delay
class class-abstractp class-existp class-reactivep class-slots class-subclasses
class-superclasses subclassp superclassp browse-classes describe-class message-handler-existp
slot-allowed-classes slot-allowed-values slot-cardinality slot-default-value slot-delete$
slot-direct-accessp slot-direct-delete$ slot-direct-insert$ slot-direct-replace$ slot-existp
slot-facets slot-initablep slot-insert$ slot-publicp slot-range slot-replace$ slot-sources
slot-types slot-writablep get put dynamic-get dynamic-put
call-next-handler call-next-method call-specific-method override-next-handler
override-next-method next-handlerp next-methodp preview-generic preview-send
sort
read readline read-number get-char
set-strategy set-salience-evaluation set-fact-duplication set-dynamic-constraint-checking
set-sequence-operator-recognition set-reset-globals set-class-defaults-mode set-beta-memory-resizing
set-current-module conserve-mem release-mem
"""

#: Functions that read a router: allowed on the terminal only (no argument, or
#: ``t``/``stdin``); ``open`` is refused, so no other name leads to a file.
TERMINAL_READERS = frozenset({"read", "readline", "read-number", "get-char"})
TERMINAL_NAMES = frozenset({"t", "stdin"})

#: Side-effect-free CLIPS functions (plus the fact/instance functions rules
#: need); a call to anything else must be registered or defined in the KB.
SAFE_FUNCTIONS: frozenset[str] = frozenset(_SAFE.split())

#: Refused whatever the caller allows, with the reason shown to the user.
REFUSED_FUNCTIONS: dict[str, str] = {
    "system": "runs a shell command",
    "open": "opens a file", "close": "closes a file router", "with-open-file": "opens a file",
    "remove": "deletes a file", "rename": "renames a file", "chdir": "changes the working directory",
    "unget-char": "works on an input router", "put-char": "writes to a router",
    "flush": "works on a file router", "rewind": "works on a file router", "seek": "works on a file router",
    "tell": "works on a file router",
    "fetch": "loads a file", "toss": "unloads a text file", "print-region": "reads a loaded text file",
    "get-region": "reads a loaded text file",
    "eval": "evaluates a string as code", "build": "evaluates a string as a construct",
    "funcall": "calls a function chosen at run time", "expand$": "only serves funcall",
    "python-function": "calls a Python function by a name chosen at run time",
    "call": "calls external code", "new": "creates external objects",
    "check-syntax": "parses a string as a construct",
    "load": "loads a file", "load*": "loads a file", "batch": "runs a command file",
    "batch*": "runs a command file", "bload": "loads a binary image", "bsave": "writes a file",
    "save": "writes a file", "save-facts": "writes a file", "load-facts": "reads a file",
    "bload-facts": "reads a file", "bsave-facts": "writes a file",
    "save-instances": "writes a file", "load-instances": "reads a file", "bload-instances": "reads a file",
    "bsave-instances": "writes a file", "restore-instances": "reads a file",
    "dribble-on": "copies the session to a file", "dribble-off": "closes a dribble file",
    "constructs-to-c": "writes C files",
    "exit": "ends the process", "clear": "clears the engine", "reset": "resets the engine",
    "run": "runs the engine from inside itself",
    "set-locale": "changes an engine setting", "set-profile-percent-threshold": "changes an engine setting",
    "watch": "changes the engine's trace", "unwatch": "changes the engine's trace",
    "set-break": "sets a breakpoint", "remove-break": "removes a breakpoint",
    "profile": "changes profiling", "profile-reset": "changes profiling",
    "join-activity": "changes profiling", "join-activity-reset": "changes profiling",
    "undefclass": "removes a construct", "undeffacts": "removes a construct",
    "undeffunction": "removes a construct", "undefgeneric": "removes a construct",
    "undefglobal": "removes a construct", "undefinstances": "removes a construct",
    "undefmessage-handler": "removes a construct", "undefmethod": "removes a construct",
    "undefrule": "removes a construct", "undeftemplate": "removes a construct",
    "list-watch-items": "is an interactive command",
    "rules": "is an interactive command",
}

#: What differs from one evaluation to the next (the clock, random numbers, memory use).
_DIFFERS = ("random", "seed", "time", "local-time", "gm-time", "timer", "mem-used", "mem-requests")

#: Safe functions that change facts or instances or send messages: refused in
#: what CLIPS evaluates while loading (defglobal values, static defaults,
#: salience), where the templates of the KB may not all be read yet and where
#: a pattern's test or a message handler would run in the middle of the load.
LOAD_TIME_REFUSED: dict[str, str] = {
    **dict.fromkeys(("assert", "assert-string", "str-assert", "retract", "modify", "duplicate"),
                    "changes the facts"),
    **dict.fromkeys(("make-instance", "active-make-instance", "initialize-instance",
                     "active-initialize-instance", "unmake-instance", "delete-instance", "modify-instance",
                     "active-modify-instance", "message-modify-instance", "active-message-modify-instance",
                     "duplicate-instance", "active-duplicate-instance", "message-duplicate-instance",
                     "active-message-duplicate-instance", "send", "put", "dynamic-put", "slot-insert$",
                     "slot-replace$", "slot-delete$", "slot-direct-insert$", "slot-direct-replace$",
                     "slot-direct-delete$", "init-slots"), "changes instances or sends a message"),
    **dict.fromkeys(("while", "loop-for-count"), "loops, and a load must end"),
    # The engine first tries each load in a child process under budgets: what a
    # load evaluates must come out the same there and then in the engine.
    **dict.fromkeys(_DIFFERS, "differs from one load to the next"),
}

#: Refused in what a reset evaluates (deffacts and definstances values, a slot's
#: default-dynamic): the load trial resets too, and must come out as the engine.
RESET_TIME_REFUSED: frozenset[str] = frozenset(_DIFFERS)

#: Every function of CLIPS 6.4.2 as clipspy 1.0.6 lists them (``get-function-list``),
#: less the internal ones in parentheses. Used to tell, in a fact of an unknown
#: template, a slot name from a function call; a test keeps it in step with CLIPS.
CLIPS_FUNCTIONS: frozenset[str] = SAFE_FUNCTIONS | frozenset(REFUSED_FUNCTIONS)

_CE_KEYWORDS = frozenset({"not", "and", "or", "exists", "forall", "logical"})

# ---------------------------------------------------------------------------- reading


@dataclass(frozen=True)
class Atom:
    """A symbol, number, variable, connective or string, with its line."""

    text: str
    line: int
    is_string: bool = False

    @property
    def is_variable(self) -> bool:
        return not self.is_string and (self.text.startswith("?") or self.text.startswith("$?"))

    @property
    def is_symbol(self) -> bool:
        return not self.is_string and not self.is_variable


@dataclass
class SList:
    """A parenthesised list; ``line`` is the line of its ``(``."""

    items: list
    line: int

    @property
    def head(self) -> str | None:
        """The first item's text when it is a plain symbol (the name in call position)."""
        if self.items and isinstance(self.items[0], Atom) and self.items[0].is_symbol:
            return self.items[0].text
        return None


class ClpSyntaxError(Exception):
    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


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


def _tokens(text: str) -> Iterator[tuple[str, str, int]]:
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise ClpSyntaxError(line, "NUL byte in the text (CLIPS would end the text there)")
    line = 1
    start = 1 if text.startswith(_BOM) else 0
    for m in _TOKEN.finditer(text, start):
        kind = m.lastgroup
        value = m.group()
        if kind == "nl":
            line += 1
        elif kind in ("ws", "comment"):
            continue
        elif kind == "badstr":
            raise ClpSyntaxError(line, "unterminated string")
        elif kind == "ctrl":
            raise ClpSyntaxError(line, f"control character U+{ord(value):04X} outside a string "
                                       f"(CLIPS reads it as a token of its own)")
        else:
            if kind == "sym" and value[0] in "?$":
                name = value[1:] if value[0] == "?" else (value[2:] if value.startswith("$?") else "")
                if name and name[0] != "*" and not (name[0].isalpha() or ord(name[0]) > 127):
                    # CLIPS reads the '?' as a wildcard and refuses what follows
                    raise ClpSyntaxError(line, f"'{name[0]}' is not valid as the first character of a "
                                               f"variable name ({value})")
            yield kind, value, line
            if kind == "str":
                line += len(_NEWLINES.findall(value))


def parse_clp(text: str) -> list:
    """Read CLIPS text into top-level :class:`Atom`/:class:`SList` items.

    Raises :class:`ClpSyntaxError` (line, message) on an unterminated string,
    an unbalanced parenthesis or nesting deeper than :data:`MAX_DEPTH`.

    >>> [x.head for x in parse_clp('(deffacts a (b "c)")) ; (d\\n(e)')]
    ['deffacts', 'e']
    """
    top: list = []
    stack: list[SList] = []
    for kind, value, line in _tokens(text):
        if kind == "lp":
            if len(stack) >= MAX_DEPTH:
                raise ClpSyntaxError(line, f"parentheses nested deeper than {MAX_DEPTH}")
            lst = SList([], line)
            (stack[-1].items if stack else top).append(lst)
            stack.append(lst)
        elif kind == "rp":
            if not stack:
                raise ClpSyntaxError(line, "unexpected ')' with no matching '('")
            stack.pop()
        else:
            atom = Atom(value, line, is_string=(kind == "str"))
            (stack[-1].items if stack else top).append(atom)
    if stack:
        raise ClpSyntaxError(stack[0].line, "'(' opened here is never closed"
                             + (f" (innermost open at line {stack[-1].line})" if len(stack) > 1 else ""))
    return top


# ---------------------------------------------------------------------------- definitions


@dataclass
class ClpDefinitions:
    """Functions and templates a text defines, for checking the files that use them."""

    functions: set[str] = field(default_factory=set)
    templates: dict[str, set[str]] = field(default_factory=dict)

    def update(self, other: "ClpDefinitions") -> None:
        self.functions |= other.functions
        for name, slots in other.templates.items():
            self.templates.setdefault(name, set()).update(slots)


def _base(name: str) -> str:
    return name.split("::")[-1]


def _unquote(literal: str) -> str:
    """The value of a CLIPS string token: quotes off, each backslash escape resolved."""
    return re.sub(r"\\(.)", r"\1", literal[1:-1], flags=re.DOTALL)


def _moved(node, lines: int):
    """``node`` with every line number shifted by ``lines`` (text read out of a string)."""
    if isinstance(node, Atom):
        return Atom(node.text, node.line + lines, node.is_string)
    return SList([_moved(i, lines) for i in node.items], node.line + lines)


# A format directive: flags, width, precision, conversion (CLIPS's own set).
_DIRECTIVE = re.compile(r"%([-+ #0]*)(\d*)(?:\.(\d*))?([a-zA-Z%])")


def _definitions(items: list) -> ClpDefinitions:
    defs = ClpDefinitions()
    for item in items:
        if not isinstance(item, SList) or item.head not in CONSTRUCTS or len(item.items) < 2:
            continue
        name_atom = item.items[1]
        if not (isinstance(name_atom, Atom) and name_atom.is_symbol):
            continue
        name = _base(name_atom.text)
        if item.head in ("deffunction", "defgeneric", "defmethod"):
            defs.functions.add(name)
        elif item.head == "deftemplate":
            defs.templates[name] = _template_slot_names(item)
    return defs


_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_TYPES = frozenset("SYMBOL STRING LEXEME INTEGER FLOAT NUMBER INSTANCE-NAME INSTANCE-ADDRESS INSTANCE "
                   "EXTERNAL-ADDRESS FACT-ADDRESS".split())
_RESERVED = frozenset({"test", "and", "or", "not", "exists", "forall", "logical", "object", "declare",
                       "initial-fact", "=>", "<-"})
# What each allowed-* facet takes (besides ?VARIABLE alone).
_ALLOWED: dict[str, object] = {
    "allowed-symbols": lambda a: _plain_symbol(a), "allowed-strings": lambda a: a.is_string,
    "allowed-lexemes": lambda a: a.is_string or _plain_symbol(a),
    "allowed-integers": lambda a: a.is_symbol and re.fullmatch(r"[+-]?\d+", a.text) is not None,
    "allowed-floats": lambda a: a.is_symbol and _NUMBER.fullmatch(a.text) is not None
    and re.fullmatch(r"[+-]?\d+", a.text) is None,
    "allowed-numbers": lambda a: a.is_symbol and _NUMBER.fullmatch(a.text) is not None,
    "allowed-values": lambda a: not a.is_variable,
}
# Functions whose value is one field: a default-dynamic of a single slot may call them.
_ONE_FIELD = frozenset({"gensym", "gensym*", "time", "random", "str-cat", "sym-cat", "+", "-", "*", "/",
                        "integer", "float", "abs", "max", "min", "round", "upcase", "lowcase"})


def _plain_symbol(a) -> bool:
    return isinstance(a, Atom) and a.is_symbol and not _NUMBER.fullmatch(a.text) \
        and a.text not in ("&", "|", "~", ":", "=")


def _field_type(a: Atom) -> str:
    if a.is_string:
        return "STRING"
    if re.fullmatch(r"[+-]?\d+", a.text):
        return "INTEGER"
    if _NUMBER.fullmatch(a.text):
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


def _sound_template(node: SList) -> bool:
    """Whether CLIPS surely accepts this deftemplate (checked conservatively:
    no facet combination whose constraints could conflict). A template CLIPS
    refuses leaves its name an ordered fact whose nested lists are calls."""
    items = node.items[2:]
    if not _plain_symbol(node.items[1]) or _base(node.items[1].text) in _RESERVED:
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
        if types and allowed and not all(
                isinstance(a, Atom) and _field_type(a) in _type_set(types) for a in allowed[0].items[1:]):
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
                    if types and _field_type(a) not in _type_set(types):
                        return False
                    if allowed and a.text not in {x.text for x in allowed[0].items[1:]}:
                        return False
            elif f.head == "default-dynamic":
                if constraints or (single and not (len(args) == 1 and (
                        (isinstance(args[0], Atom) and not args[0].is_variable)
                        or (isinstance(args[0], SList) and args[0].head in _ONE_FIELD)))):
                    return False
            else:
                return False
    return True


def _template_slot_names(node: SList) -> set[str]:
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
        return _definitions(parse_clp(text))
    except ClpSyntaxError:
        return ClpDefinitions()


def _builtin_definitions() -> ClpDefinitions:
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


# ---------------------------------------------------------------------------- checking


class _Walker:
    def __init__(self, path: str, allowed: frozenset[str], functions: frozenset[str],
                 templates: Mapping[str, set[str]]) -> None:
        self.path = path
        self.allowed = allowed
        self.functions = functions
        self.templates = templates      # defined by other files: they may load after this one
        # Templates this text has defined so far, by (module, name). CLIPS reads a
        # fact of a template it does not know yet, or cannot see from the current
        # module, as an ordered fact whose nested lists are function calls.
        self.local: dict[tuple[str, str], set[str]] = {}
        self.module = ""               # the current module; "" until a defmodule names one
        self.modules = {"MAIN"}        # modules known to exist
        self.stretches = 0             # numbers the stretches of text in a module not known for sure
        self.load_time = False         # walking an expression CLIPS evaluates while it loads the file
        self.loops = 1                 # iterations of the literal loop-for-count loops around this point
        self.at_reset = False          # walking what a reset evaluates (deffacts values, default-dynamic)
        self.used: set[tuple[str, str]] = set()   # (module, name) read as a fact or pattern so far
        self.diags: list[Diagnostic] = []

    # -- reporting -----------------------------------------------------------
    def syntax(self, line: int, message: str) -> None:
        self.diags.append(Diagnostic(self.path, line, "KB301", message))

    def is_allowed(self, name: str) -> bool:
        base = _base(name)
        if base in REFUSED_FUNCTIONS:
            return False
        return base in SAFE_FUNCTIONS or name in self.allowed or base in self.allowed or base in self.functions

    def call(self, atom: Atom, ctx: str) -> bool:
        name = _base(atom.text)
        if name in REFUSED_FUNCTIONS:
            self.diags.append(Diagnostic(self.path, atom.line, "KB401",
                                         f"unsafe call to '{name}' ({REFUSED_FUNCTIONS[name]}) in {ctx}"))
            return False
        if not self.is_allowed(atom.text):
            self.diags.append(Diagnostic(
                self.path, atom.line, "KB402",
                f"unsafe call to '{name}' in {ctx}: not a safe CLIPS function, a registered "
                f"function or a deffunction of the KB"))
            return False
        if self.at_reset and name in RESET_TIME_REFUSED:
            self.diags.append(Diagnostic(
                self.path, atom.line, "KB404",
                f"unsafe call to '{name}' (differs from one reset to the next) in {ctx}: CLIPS evaluates "
                f"this at a reset, which the load trial makes too, and the two must come out the same "
                f"(move it into a rule action)"))
            return False
        if self.load_time and (name in LOAD_TIME_REFUSED or name in self.functions or name in self.allowed
                               or atom.text in self.allowed):
            what = "a function of the KB" if name in self.functions else (
                LOAD_TIME_REFUSED.get(name) or "a function of the engine")
            self.diags.append(Diagnostic(
                self.path, atom.line, "KB404",
                f"unsafe call to '{name}' ({what}) in {ctx}: CLIPS evaluates this while it loads the "
                f"file, before it has read the whole KB, so it may not change facts or instances or call "
                f"the KB's functions (move it into a rule action or a deffacts)"))
            return False
        return True

    # -- expressions (call positions) ----------------------------------------
    def expr(self, node, ctx: str) -> None:
        if isinstance(node, Atom) or not node.items:
            return
        first = node.items[0]
        if isinstance(first, SList):          # ((f) ...) is no CLIPS, but look inside
            for item in node.items:
                self.expr(item, ctx)
            return
        if first.is_variable:                 # (?i 1 10), ((?f tmpl)) bindings: values are calls
            for item in node.items[1:]:
                self.expr(item, ctx)
            return
        if first.is_string:
            for item in node.items[1:]:
                self.expr(item, ctx)
            return
        self.call(first, ctx)
        name = _base(first.text)
        args = node.items[1:]
        if name == "assert":
            for fact in args:
                self.fact(fact, ctx)
        elif name in ("modify", "duplicate"):
            if args:
                self.expr(args[0], ctx)
            for spec in args[1:]:
                self.slot_values(spec, ctx)
        elif name in ("make-instance", "active-make-instance"):
            self.instance(args, ctx)
        elif name.endswith("modify-instance") or name.endswith("duplicate-instance"):
            if args:
                self.expr(args[0], ctx)
            for spec in args[1:]:
                self.slot_values(spec, ctx)
        elif name == "switch":
            if args:
                self.expr(args[0], ctx)
            for case in args[1:]:
                if isinstance(case, SList) and case.head in ("case", "default"):
                    for item in case.items[1:]:
                        self.expr(item, ctx)
                else:
                    self.expr(case, ctx)
        elif name in ("assert-string", "str-assert"):
            self.fact_string(first, args, ctx)
        elif name == "format":
            self.format(first, args, ctx)
        elif name in TERMINAL_READERS:
            for item in args:
                self.expr(item, ctx)
            if args and not (isinstance(args[0], Atom) and args[0].is_symbol and args[0].text in TERMINAL_NAMES):
                self.diags.append(Diagnostic(
                    self.path, first.line, "KB401",
                    f"unsafe call to '{name}' in {ctx}: it may read the terminal only (no argument, "
                    f"'t' or 'stdin'), not another router"))
        elif name == "random":
            self.random(first, args, ctx)
        elif name == "loop-for-count":
            self.loop_count(first, args, ctx)
        elif name == "sort":
            if args and isinstance(args[0], Atom) and args[0].is_symbol:
                self.call(args[0], ctx + " (the function 'sort' calls)")
            elif args:
                self.diags.append(Diagnostic(self.path, first.line, "KB401",
                                             f"unsafe call to 'sort' in {ctx}: its first argument must "
                                             f"name the comparison function literally"))
            for item in args[1:]:
                self.expr(item, ctx)
        else:
            for item in args:
                self.expr(item, ctx)

    def random(self, head: Atom, args: list, ctx: str) -> None:
        """``(random lo hi)``: CLIPS divides by ``hi - lo + 1``, which overflows to 0
        over the whole integer range and kills the process (SIGFPE); so the bounds
        must be literal integers less than 2**62 apart."""
        for item in args:
            self.expr(item, ctx)
        if not args:
            return
        ints = [int(a.text) for a in args if isinstance(a, Atom) and a.is_symbol and _INT.fullmatch(a.text)]
        if len(args) == 2 and len(ints) == 2 and 0 <= ints[1] - ints[0] < 2**62:
            return
        self.diags.append(Diagnostic(
            self.path, head.line, "KB401",
            f"unsafe call to 'random' in {ctx}: its bounds must be two literal integers, the second "
            f"at most 2**62 above the first (over a wider range CLIPS divides by zero and the process dies)"))

    def loop_count(self, head: Atom, args: list, ctx: str) -> None:
        """``(loop-for-count N ...)`` / ``(loop-for-count (?i lo hi) ...)``: a literal
        count over :data:`MAX_LITERAL_LOOP` is a hang, refused (the run budget is
        the backstop for counts computed at run time)."""
        count = 1
        if args:
            spec = args[0]
            bounds = spec.items[1:] if isinstance(spec, SList) else [spec]
            lits = [int(b.text) for b in bounds if isinstance(b, Atom) and b.is_symbol and _INT.fullmatch(b.text)]
            if len(lits) == len(bounds) and lits:
                count = max(1, lits[-1] - (lits[0] if len(lits) > 1 else 1) + 1)
        outer = self.loops
        total = outer * count  # loops nested in one another multiply
        if total > MAX_LITERAL_LOOP:
            nested = f" ({count:,} inside loops of {outer:,})" if outer > 1 else ""
            self.diags.append(Diagnostic(
                self.path, head.line, "KB401",
                f"unsafe call to 'loop-for-count' in {ctx}: {total:,} iterations{nested} (at most "
                f"{MAX_LITERAL_LOOP:,}): the run would not end"))
            total = 1  # one diagnostic per loop nest
        self.loops = total
        try:
            for item in args:
                self.expr(item, ctx)
        finally:
            self.loops = outer

    def fact_string(self, head: Atom, args: list, ctx: str) -> None:
        """``(assert-string "...")``: CLIPS parses the string as a fact and calls the
        functions in it, so the string must be literal and is checked as a fact."""
        name = head.text
        if len(args) != 1 or not (isinstance(args[0], Atom) and args[0].is_string):
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to '{_base(name)}' in {ctx}: CLIPS reads its string "
                                         f"as a fact and calls the functions in it, so it must be one "
                                         f"literal string (or use 'assert')"))
            return
        literal = args[0]
        try:
            inner = parse_clp(_unquote(literal.text))
        except ClpSyntaxError as exc:
            inner, problem = [], exc.message
        else:
            problem = "" if len(inner) == 1 and isinstance(inner[0], SList) else "it must hold one fact"
        if problem:
            self.diags.append(Diagnostic(self.path, literal.line, "KB401",
                                         f"unsafe call to '{_base(name)}' in {ctx}: cannot read its "
                                         f"string as a fact ({problem})"))
            return
        self.fact(_moved(inner[0], literal.line - 1), f"{ctx} (the fact '{_base(name)}' reads)")

    def format(self, head: Atom, args: list, ctx: str) -> None:
        """``(format name "control" args...)``: CLIPS 6.4.2 formats numbers into a
        fixed buffer and corrupts memory past ~250 characters (a width of 300, or
        ``%f`` of 1e230, crash the process), so the control string must be literal,
        widths and precisions at most 99, and ``%f`` (unbounded) is refused."""
        for item in args:
            self.expr(item, ctx)
        if len(args) < 2:
            return
        control = args[1]
        if not (isinstance(control, Atom) and control.is_string):
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to 'format' in {ctx}: its control string must be "
                                         f"literal (CLIPS's format overflows a buffer on long fields)"))
            return
        for m in _DIRECTIVE.finditer(_unquote(control.text)):
            width, precision, conv = m.group(2), m.group(3), m.group(4)
            if conv == "f" or max(int(width or 0), int(precision or 0)) > 99:
                self.diags.append(Diagnostic(
                    self.path, control.line, "KB401",
                    f"unsafe call to 'format' in {ctx}: directive '{m.group()}' can overflow CLIPS's "
                    f"format buffer and crash the supervisor (use widths and precisions up to 99, "
                    f"and %e or %g instead of %f)"))
            elif conv == "c":
                # (format nil "%c" 255) makes a string that is not UTF-8: every
                # later read of it (output, facts) fails in Python
                self.diags.append(Diagnostic(
                    self.path, control.line, "KB401",
                    f"unsafe call to 'format' in {ctx}: directive '{m.group()}' writes a raw byte, "
                    f"which can make text that is not UTF-8 (write the character itself instead)"))

    def slot_values(self, spec, ctx: str) -> None:
        """``(slot-name value...)``: the name is data, the values are expressions."""
        if isinstance(spec, SList):
            for item in spec.items[1:]:
                self.expr(item, ctx)
        else:
            self.expr(spec, ctx)

    def fact(self, fact, ctx: str) -> None:
        """An asserted or deffacts fact: template slots, or ordered fields where lists are calls."""
        if not isinstance(fact, SList) or not fact.items:
            self.expr(fact, ctx)
            return
        name = fact.head
        if name is None:
            self.expr(fact, ctx)
            return
        module, base = (name.rsplit("::", 1)[0].split("::")[-1], _base(name)) if "::" in name \
            else (self.module, name)
        self.used.add((module, base))
        if (module, base) in self.local and not self.load_time:
            for spec in fact.items[1:]:
                self.slot_values(spec, ctx)
            return
        # A template of another file, of another module or defined further down
        # this text is no template yet when CLIPS reads this fact, if that file
        # loads later or the module does not import it: then CLIPS reads an
        # ordered fact and calls the nested lists. So each nested list is read
        # both ways: as a call when its head is a CLIPS function, else as a slot.
        elsewhere = base in self.templates or any(b == base for _, b in self.local)
        for item in fact.items[1:]:
            if isinstance(item, SList) and item.head is not None:
                head = _base(item.head)
                if self.is_allowed(item.head):
                    self.expr(item, ctx)
                elif head in CLIPS_FUNCTIONS:
                    # CLIPS may call it: refuse, but say how to make it a slot
                    if elsewhere:
                        why = (f"CLIPS calls it if template '{base}' is not defined when this is read: "
                               f"define the template earlier in this file and module, or rename the slot")
                    else:
                        why = (f"CLIPS calls it, since no template '{base}' is known; if '{head}' is a "
                               f"slot, define the template earlier in this file and module")
                    self.expr(item, f"{ctx} ({why})")
                else:  # not a function at all: CLIPS reads it as a slot of a template defined elsewhere
                    self.slot_values(item, ctx)
            else:
                self.expr(item, ctx)

    def instance(self, args: list, ctx: str) -> None:
        """``[name] of class (slot value...)...`` of make-instance and definstances."""
        of = next((i for i, a in enumerate(args) if isinstance(a, Atom) and a.text == "of"), None)
        if of is None:
            for a in args:
                self.expr(a, ctx)
            return
        for a in args[:of + 2]:
            self.expr(a, ctx)
        for spec in args[of + 2:]:
            self.slot_values(spec, ctx)

    # -- patterns ---------------------------------------------------------------
    def ce(self, node, ctx: str) -> None:
        """A conditional element of a rule's left-hand side."""
        if not isinstance(node, SList):
            return
        head = node.head
        if head == "test":
            for item in node.items[1:]:
                self.expr(item, ctx.replace("pattern", "test CE"))
        elif head in _CE_KEYWORDS:
            for item in node.items[1:]:
                self.ce(item, ctx)
        else:
            if head is not None:  # a pattern of a template not yet defined makes it an ordered one
                self.used.add((head.rsplit("::", 1)[0].split("::")[-1], _base(head)) if "::" in head
                              else (self.module, head))
            self.pattern(node, ctx)

    def pattern(self, node: SList, ctx: str) -> None:
        """Data, except what follows a ``:`` (predicate) or ``=`` (return value) constraint."""
        items = node.items
        for i, item in enumerate(items):
            if isinstance(item, SList):
                prev = items[i - 1] if i else None
                if isinstance(prev, Atom) and prev.is_symbol and prev.text in (":", "="):
                    self.expr(item, ctx + f" ('{prev.text}' constraint)")
                else:
                    self.pattern(item, ctx)

    # -- constructs ---------------------------------------------------------------
    def construct(self, node: SList) -> None:
        kind = node.head
        items = node.items
        if len(items) < 2 or not (isinstance(items[1], Atom) and items[1].is_symbol):
            if kind == "defglobal":
                self.defglobal(node, 1)
                return
            self.syntax(node.line, f"{kind} needs a name")
            return
        # The construct's module becomes the current one: 'defmodule B',
        # '(deffacts B::d ...)' and '(defglobal B ...)' all switch to B.
        # A module this text has not defined may not exist (CLIPS then refuses the
        # construct and stays where it was) and a defmodule may be refused as a
        # redefinition: from there on the module is "some module", the same for
        # the rest of that stretch of text but no module that a name can prefix.
        if kind == "defmodule":
            new = items[1].text not in self.modules
            self.modules.add(items[1].text)
            self.module = items[1].text if new else self._unknown_module()
        elif kind == "defglobal" or "::" in items[1].text:
            module = items[1].text if kind == "defglobal" else items[1].text.rsplit("::", 1)[0].split("::")[-1]
            self.module = module if module in self.modules else self._unknown_module()
        name = _base(items[1].text)
        if kind in ("deffunction", "defgeneric", "defmethod") and name in REFUSED_FUNCTIONS:
            self.diags.append(Diagnostic(self.path, items[1].line, "KB403",
                                         f"{kind} '{name}' would redefine the refused function '{name}'"))
        getattr(self, "c_" + kind.replace("-", "_"))(node, name)

    def _unknown_module(self) -> str:
        self.stretches += 1
        return f"?{self.stretches}"  # '?' starts no module name

    def reset_expr(self, node, ctx: str) -> None:
        """``expr`` for an expression CLIPS evaluates when a fact is made, at a
        reset too (a slot's ``default-dynamic``)."""
        was, self.at_reset = self.at_reset, True
        try:
            self.expr(node, ctx)
        finally:
            self.at_reset = was

    def loading(self, node, ctx: str) -> None:
        """``expr`` for an expression CLIPS evaluates while loading the file."""
        was, self.load_time = self.load_time, True
        try:
            self.expr(node, ctx)
        finally:
            self.load_time = was

    def c_defrule(self, node: SList, name: str) -> None:
        body = node.items[2:]
        arrow = next((i for i, x in enumerate(body) if isinstance(x, Atom) and x.text == "=>"), None)
        if arrow is None:
            self.syntax(node.line, f"rule '{name}' has no '=>'")
            lhs, rhs = body, []
        else:
            lhs, rhs = body[:arrow], body[arrow + 1:]
        for item in lhs:
            if isinstance(item, SList) and item.head == "declare":
                for decl in item.items[1:]:
                    if isinstance(decl, SList):
                        for v in decl.items[1:]:
                            self.loading(v, f"rule '{name}' {decl.head or 'declaration'}")
            elif isinstance(item, SList):
                self.ce(item, f"rule '{name}' pattern")
        for action in rhs:
            self.expr(action, f"rule '{name}' action")

    def _slots(self, node: SList, what: str) -> None:
        for slot in node.items[2:]:
            if not isinstance(slot, SList):
                continue
            if slot.head in ("slot", "multislot", "single-slot", "field", "multifield"):
                sname = slot.items[1].text if len(slot.items) > 1 and isinstance(slot.items[1], Atom) else "?"
                for facet in slot.items[2:]:
                    if isinstance(facet, SList) and facet.head in ("default", "default-dynamic"):
                        for v in facet.items[1:]:
                            # a static default is evaluated when the construct is read
                            walk = self.loading if facet.head == "default" else self.reset_expr
                            walk(v, f"{what} slot '{sname}' {facet.head}")

    def c_deftemplate(self, node: SList, name: str) -> None:
        self._slots(node, f"template '{name}'")
        # Only a definition CLIPS surely accepts, of a name not yet read as an
        # ordered fact or pattern (that makes CLIPS refuse it), is a template.
        # The name is checked against every module's use: the text's first
        # stretch ("") may well be MAIN.
        if (not self.module.startswith("?") or "::" not in node.items[1].text) \
                and all(b != name for _, b in self.used) and _sound_template(node):
            self.local[(self.module, name)] = _template_slot_names(node)
        else:
            # a redefinition CLIPS refuses has taken the old definition away too
            self.local.pop((self.module, name), None)

    def c_defclass(self, node: SList, name: str) -> None:
        self._slots(node, f"class '{name}'")

    def c_deffacts(self, node: SList, name: str) -> None:
        was, self.at_reset = self.at_reset, True
        try:
            for fact in node.items[2:]:
                if isinstance(fact, SList):
                    self.fact(fact, f"deffacts '{name}'")
        finally:
            self.at_reset = was

    def c_definstances(self, node: SList, name: str) -> None:
        was, self.at_reset = self.at_reset, True
        try:
            for inst in node.items[2:]:
                if isinstance(inst, SList):
                    self.instance(inst.items, f"definstances '{name}'")
        finally:
            self.at_reset = was

    def defglobal(self, node: SList, start: int) -> None:
        items = node.items
        for i in range(start, len(items)):
            if isinstance(items[i], Atom) and items[i].text == "=" and i + 1 < len(items):
                var = items[i - 1].text if i > 0 and isinstance(items[i - 1], Atom) else "?"
                self.loading(items[i + 1], f"defglobal '{var}' value")

    def c_defglobal(self, node: SList, name: str) -> None:
        self.defglobal(node, 1)

    def _body(self, node: SList, after: int, ctx: str, method: bool = False) -> None:
        """Skip optional index/comment, take the parameter list, then the actions."""
        rest = node.items[after:]
        params_at = next((i for i, x in enumerate(rest) if isinstance(x, SList)), None)
        if params_at is None:
            return
        if method:
            for p in rest[params_at].items:
                if isinstance(p, SList):  # (?x INTEGER (> ?x 0)): the query is a call
                    for q in p.items[1:]:
                        self.expr(q, f"{ctx} parameter query")
        for action in rest[params_at + 1:]:
            self.expr(action, f"{ctx} body")

    def c_deffunction(self, node: SList, name: str) -> None:
        self._body(node, 2, f"deffunction '{name}'")

    def c_defmethod(self, node: SList, name: str) -> None:
        self._body(node, 2, f"method '{name}'", method=True)

    def c_defmessage_handler(self, node: SList, name: str) -> None:
        hname = node.items[2].text if len(node.items) > 2 and isinstance(node.items[2], Atom) else "?"
        self._body(node, 3, f"message handler '{name} {hname}'")

    def c_defgeneric(self, node: SList, name: str) -> None:
        pass

    def c_defmodule(self, node: SList, name: str) -> None:
        pass


# ---------------------------------------------------------------------------- recursion

_FUNCTION_CONSTRUCTS = ("deffunction", "defmethod", "defmessage-handler")


#: Calls under these may not happen: a recursion through them can end (a base case).
_CONDITIONAL = frozenset({"if", "while", "switch", "loop-for-count", "progn$", "foreach", "and", "or",
                          "do-for-fact", "do-for-all-facts", "delayed-do-for-all-facts", "do-for-instance",
                          "do-for-all-instances", "delayed-do-for-all-instances"})


def _callees(node, out: set[str]) -> None:
    """The calls ``node`` always makes (not those under a condition or loop)."""
    if not isinstance(node, SList):
        return
    head = node.head
    if head is not None and _base(head) in _CONDITIONAL:
        if _base(head) in ("if", "while", "switch") and len(node.items) > 1:
            _callees(node.items[1], out)  # the condition itself is always evaluated
        return
    if head is not None:
        out.add(_base(head))
        if _base(head) == "send" and len(node.items) > 2 and isinstance(node.items[2], Atom) \
                and node.items[2].is_symbol:
            out.add("message " + node.items[2].text)
    for item in node.items:
        _callees(item, out)


def call_graph(items: list) -> dict[str, tuple[int, set[str]]]:
    """What each deffunction, generic function (its methods) and message (its
    handlers) of parsed ``items`` always calls, whatever its arguments: name ->
    (line defined, callee names).
    A message is named ``"message <name>"``; what ``send`` sends with a literal
    message name is an edge to it."""
    graph: dict[str, tuple[int, set[str]]] = {}
    for node in items:
        if not isinstance(node, SList) or node.head is None or _base(node.head) not in _FUNCTION_CONSTRUCTS:
            continue
        kind = _base(node.head)
        at = 2 if kind == "defmessage-handler" else 1
        if len(node.items) <= at or not isinstance(node.items[at], Atom):
            continue
        name = node.items[at].text if kind != "defmessage-handler" else "message " + node.items[at].text
        name = name if kind == "defmessage-handler" else _base(name)
        line, calls = graph.setdefault(name, (node.line, set()))
        for item in node.items[at + 1:]:
            _callees(item, calls)
    return graph


def recursion_diagnostics(graphs: list[tuple[str, dict[str, tuple[int, set[str]]]]]) -> list[Diagnostic]:
    """``KB407`` for every function, generic function or message on a cycle of
    calls it always makes (no condition, loop or base case on the way), across
    the ``(path, call_graph)`` of the files that load together: such a
    recursion never ends. CLIPS has no limit on the depth of calls: it
    overflows the C stack and kills the process, which no budget can catch.
    A recursion with a base case is not refused (it may still go too deep)."""
    where: dict[str, tuple[str, int]] = {}
    edges: dict[str, set[str]] = {}
    for path, graph in graphs:
        for name, (line, calls) in graph.items():
            where.setdefault(name, (path, line))
            edges.setdefault(name, set()).update(calls)
    for name in edges:
        edges[name] &= set(edges)
    # Tarjan's strongly connected components, iteratively
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    cyclic: list[list[str]] = []
    counter = 0
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on.add(child)
                    work.append((child, iter(sorted(edges[child]))))
                elif child in on:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                members = []
                while True:
                    m = stack.pop()
                    on.discard(m)
                    members.append(m)
                    if m == node:
                        break
                if len(members) > 1 or node in edges[node]:
                    cyclic.append(sorted(members))
    diags = []
    for members in cyclic:
        cycle = " -> ".join(members + [members[0]]) if len(members) > 1 else f"{members[0]} -> {members[0]}"
        for name in members:
            path, line = where[name]
            what = name if name.startswith("message ") else f"function '{name}'"
            diags.append(Diagnostic(path, line, "KB407",
                                    f"recursive {what} with no base case (calls: {cycle}, whatever the "
                                    f"arguments): the recursion never ends, and CLIPS, which has no limit on "
                                    f"the depth of calls, dies of it (put the recursive call under an 'if')"))
    return diags


def check_clp(text: str, path: str = "<input>", allowed: Iterable[str] = frozenset(),
              deffunctions: Iterable[str] = frozenset(), *,
              templates: Mapping[str, Iterable[str]] | None = None,
              present: Iterable[str] = frozenset()) -> list[Diagnostic]:
    """Every unsafe call and syntax problem of CLIPS ``text``, as diagnostics.

    ``allowed``: the registered Python functions; ``deffunctions``: functions
    defined by the other files of the KB; ``templates``: template name → slot
    names defined elsewhere (the built-in rule templates are always among
    them). A slot of a template defined elsewhere that is named like a refused
    function (``load``, ``open``) is refused, since CLIPS calls it should this
    text load first; the message says so. ``present``: templates that exist,
    seen from the current module, before ``text`` is read (those of an
    engine's loaded KB, for text typed at its shell): their slots are slots.
    An empty list means the text may be given to CLIPS. Never raises on bad
    text: a syntax error comes back as a ``KB301`` diagnostic.

    >>> [d.code for d in check_clp('(defglobal ?*x* = (eval "(system \\\\"ls\\\\")"))')]
    ['KB401']
    """
    try:
        items = parse_clp(text)
    except ClpSyntaxError as exc:
        return [Diagnostic(path, exc.line, "KB301", exc.message)]
    try:
        return _check_items(items, path, allowed, deffunctions, templates, present) + \
            recursion_diagnostics([(path, call_graph(items))])
    except Exception as exc:  # a bug of the check itself must refuse, never let text through
        log.error("the safety check failed on %s: %r", path, exc)
        return [Diagnostic(path, None, "KB301", f"the text could not be checked ({type(exc).__name__}); "
                                                f"it is refused")]


def _check_items(items: list, path: str, allowed, deffunctions, templates, present) -> list[Diagnostic]:
    early: list[Diagnostic] = []
    for line, keyword in nested_constructs(items):
        early.append(Diagnostic(path, line, "KB405",
                                f"construct keyword '{keyword}' opens a list inside another construct or "
                                f"expression: CLIPS's error recovery could read it as a construct of "
                                f"its own and run it"))
    for line, kind, message in grammar_problems(items):
        early.append(Diagnostic(path, line, "KB406", f"{message} (CLIPS's grammar refuses this {kind})"))
    own = _definitions(items)
    known_templates: dict[str, set[str]] = {k: set(v) for k, v in _builtin_definitions().templates.items()}
    for k, v in (templates or {}).items():
        known_templates.setdefault(_base(k), set()).update(v)
    w = _Walker(path, frozenset(allowed), frozenset(_base(f) for f in deffunctions) | own.functions,
                known_templates)
    for name in present:
        w.local[("", _base(name))] = known_templates.get(_base(name), set())
    for item in items:
        try:
            if isinstance(item, Atom):
                w.syntax(item.line, f"unexpected {'string' if item.is_string else repr(item.text)} "
                                    f"outside a construct")
            elif item.head in CONSTRUCTS:
                w.construct(item)
            else:
                # CLIPS's load refuses a top-level call; the shell and eval run it
                # with the whole KB loaded
                w.expr(item, "top-level expression")
        except RecursionError:
            # MAX_DEPTH keeps plain text well inside Python's limit; a fact read out of
            # an assert-string literal nests on top of the text around it
            w.syntax(item.line, "expressions nested too deep to check")
    return sorted(early + w.diags, key=lambda d: (d.line or 0, d.code, d.message))


def assert_safe(text: str, path: str = "<input>", allowed: Iterable[str] = frozenset(),
                deffunctions: Iterable[str] = frozenset(), *,
                templates: Mapping[str, Iterable[str]] | None = None,
                present: Iterable[str] = frozenset()) -> None:
    """:func:`check_clp`, raising :class:`UnsafeRuleError` with every diagnostic."""
    diags = check_clp(text, path, allowed, deffunctions, templates=templates, present=present)
    if diags:
        raise UnsafeRuleError(diagnostics=diags)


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


# What each allowed function is, for the table of decisions in docs/usage-kb.md.
_SAFE_GROUPS = [
    ("arithmetic and mathematics", "+ - * / ** div abs float integer max min mod round sqrt exp log log10 pi "
     "sin cos tan sec csc cot asin acos atan atan2 asec acsc acot sinh cosh tanh sech csch coth asinh acosh "
     "atanh asech acsch acoth deg-grad deg-rad grad-deg rad-deg"),
    ("comparison, logic and type predicates", "= <> != > >= < <= eq neq and or not numberp floatp integerp "
     "lexemep stringp symbolp evenp oddp multifieldp pointerp external-addressp fact-addressp "
     "instance-addressp instance-namep instancep type"),
    ("control flow (loops are bounded by the run's firing and time budgets)", "bind if while loop-for-count "
     "progn progn$ foreach switch return break halt try void"),
    ("multifield values", "create$ nth$ member$ subsetp delete$ delete-member$ replace$ replace-member$ "
     "insert$ explode$ implode$ subseq$ first$ rest$ length$ union$ intersection$ difference$"),
    ("strings and symbols", "str-cat sym-cat sub-string str-index str-length str-byte-length str-compare "
     "str-replace upcase lowcase string-to-field symbol-to-instance-name instance-name-to-symbol gensym "
     "gensym* setgen"),
    ("output: goes to the engine's capture (no logical name leads to a file while open is refused); "
     "format's control string is checked", "format print println printout"),
    ("terminal input only: no argument, t or stdin (the engine feeds them its input, else end of input)",
     "read readline read-number get-char"),
    ("values of the clock and random numbers (random's bounds are checked; not while loading)",
     "random seed time local-time gm-time timer"),
    ("error state of the running rules", "get-error set-error clear-error"),
    ("the rules' own facts", "assert assert-string str-assert retract modify duplicate fact-index "
     "fact-index-to-fact fact-relation fact-slot-names fact-slot-value fact-existp get-fact-list ppfact "
     "facts any-factp find-fact find-all-facts do-for-fact do-for-all-facts delayed-do-for-all-facts"),
    ("agenda and focus of this engine", "agenda matches dependencies dependents focus pop-focus "
     "clear-focus-stack get-focus get-focus-stack list-focus-stack refresh refresh-agenda"),
    ("settings that change only this engine's behaviour", "set-strategy set-salience-evaluation "
     "set-fact-duplication set-dynamic-constraint-checking set-sequence-operator-recognition "
     "set-reset-globals set-class-defaults-mode set-beta-memory-resizing set-current-module conserve-mem "
     "release-mem"),
    ("reading the engine's settings, memory and constructs (printing included)", None),
    ("objects: instances, classes and messages of this engine", "make-instance active-make-instance "
     "initialize-instance active-initialize-instance init-slots unmake-instance delete-instance send "
     "instance-address instance-name instance-existp instances ppinstance modify-instance "
     "active-modify-instance message-modify-instance active-message-modify-instance duplicate-instance "
     "active-duplicate-instance message-duplicate-instance active-message-duplicate-instance any-instancep "
     "find-instance find-all-instances do-for-instance do-for-all-instances delayed-do-for-all-instances "
     "object-pattern-match-delay slot-delete$ slot-direct-delete$ slot-direct-insert$ slot-direct-replace$ "
     "slot-insert$ slot-replace$ get put dynamic-get dynamic-put call-next-handler call-next-method "
     "call-specific-method override-next-handler override-next-method next-handlerp next-methodp "
     "preview-generic preview-send"),
    ("sort: its first argument must name an allowed function literally", "sort"),
]


def function_table() -> list[tuple[str, str, list[str]]]:
    """``(decision, why, functions)`` rows covering every function of
    :data:`CLIPS_FUNCTIONS`: the table of docs/usage-kb.md."""
    rows: list[tuple[str, str, list[str]]] = []
    placed: set[str] = set()
    rest_at = None
    for why, names in _SAFE_GROUPS:
        if names is None:
            rest_at = len(rows)
            rows.append(("allowed", why, []))
            continue
        group = names.split()
        assert set(group) <= SAFE_FUNCTIONS, set(group) - SAFE_FUNCTIONS
        rows.append(("allowed", why, group))
        placed |= set(group)
    if rest_at is not None:
        rows[rest_at] = ("allowed", rows[rest_at][1], sorted(SAFE_FUNCTIONS - placed))
    by_reason: dict[str, list[str]] = {}
    for name, why in REFUSED_FUNCTIONS.items():
        by_reason.setdefault(why, []).append(name)
    rows += [("refused", why, names) for why, names in by_reason.items()]
    return rows
