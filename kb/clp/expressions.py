"""The expression walk of the safety check: what each call position may name.

A call position (a rule action, a ``test`` CE, a constraint, a function body,
a defglobal value, a slot default, a value of an asserted fact) must name an
allowed function (:mod:`kb.clp.policy`); some allowed functions are checked on
their arguments too: ``random``'s bounds, a literal ``loop-for-count``,
``assert-string``'s fact, ``format``'s control string, ``sort``'s function,
the terminal readers' router. Facts asserted by the text are walked here as
well: a nested list in an ordered fact is a call.
"""
from __future__ import annotations

import re
from typing import Mapping

from ..errors import Diagnostic
from .policy import (
    CLIPS_FUNCTIONS, LOAD_TIME_REFUSED, MAX_LITERAL_LOOP, REFUSED_FUNCTIONS, RESET_TIME_REFUSED,
    SAFE_FUNCTIONS, SORT_COMPARATORS, TERMINAL_NAMES, TERMINAL_READERS,
)
from .reader import INTEGER, Atom, SList, base_name, string_fact, unquote

__all__ = ["ExpressionWalker", "format_problem"]

#: The functions that change or copy an instance, with slot overrides after
#: the instance (exact names: a function of the KB whose name merely ends so
#: is an ordinary call, its arguments expressions).
INSTANCE_COPIES = frozenset({"duplicate-instance", "active-duplicate-instance", "message-duplicate-instance",
                             "active-message-duplicate-instance"})
INSTANCE_CHANGES = INSTANCE_COPIES | {"modify-instance", "active-modify-instance", "message-modify-instance",
                                      "active-message-modify-instance"}

# A format directive: flags, width, precision, conversion (CLIPS's own set).
_DIRECTIVE = re.compile(r"%([-+ #0]*)(\d*)(?:\.(\d*))?([a-zA-Z%])")


#: the most directives taking an argument one ``format`` control string may hold
MAX_FORMAT_ARGUMENTS = 8

#: Functions that copy every field of their multifield arguments into a new
#: multifield in one call, and the most arguments one call of them may take
#: that are not written out (a variable holding a long multifield, a call)
MULTIFIELD_JOINERS = frozenset({"create$", "insert$", "replace$", "union$"})
MAX_JOINED = 8


def _joined_values(node) -> int:
    """Values not written out (variables, calls) ``node`` joins; a nested joiner's count with it."""
    if isinstance(node, Atom):
        return int(node.is_variable)
    if node.items and isinstance(node.items[0], Atom) and base_name(node.items[0].text) in MULTIFIELD_JOINERS:
        return sum(_joined_values(a) for a in node.items[1:])
    return 1


def format_problem(control: str) -> str | None:
    """What is wrong with a ``format`` control string (None: nothing). CLIPS's
    format only formats (``%n`` is a new line, not C's write-back), but it
    formats numbers into a fixed buffer: a width or precision over 99, or
    ``%f`` of a large number, corrupts its memory; ``%c`` writes a raw byte.
    The engine applies this to a control string made at run time too.

    >>> format_problem("%-10s %5.2e%n"), format_problem("%400d")
    (None, "directive '%400d' can overflow CLIPS's format buffer and crash the supervisor (use widths and precisions up to 99, and %e or %g instead of %f)")
    """
    taking = 0
    for m in _DIRECTIVE.finditer(control):
        width, precision, conv = m.group(2), m.group(3), m.group(4)
        taking += conv not in ("n", "r", "%")
        if taking > MAX_FORMAT_ARGUMENTS:
            # each one copies its argument into the result in one call (512 times
            # a 1 MiB string made 512 MiB, in time growing as its square)
            return (f"more than {MAX_FORMAT_ARGUMENTS} directives that take an argument: one call would "
                    f"copy that many values into its result at once (join the text in several calls)")
        if conv == "f" or max(len(width), len(precision or "")) > 2:   # (digits counted: int() may raise)
            return (f"directive '{m.group()}' can overflow CLIPS's format buffer and crash the supervisor "
                    f"(use widths and precisions up to 99, and %e or %g instead of %f)")
        if conv == "c":
            # (format nil "%c" 255) makes a string that is not UTF-8: every
            # later read of it (output, facts) fails in Python
            return (f"directive '{m.group()}' writes a raw byte, which can make text that is not UTF-8 "
                    f"(write the character itself instead)")
    return None


class _Templates(dict):
    """The templates a file defines, ``(module, name) -> slot names``, with a
    count of each name over the modules, so that asking whether any module
    defines a name takes constant time (a scan per fact was quadratic)."""

    def __init__(self):
        super().__init__()
        self._bases: dict[str, int] = {}

    def __setitem__(self, key, value):
        if key not in self:
            self._bases[key[1]] = self._bases.get(key[1], 0) + 1
        super().__setitem__(key, value)

    def pop(self, key, *default):
        if key in self:
            left = self._bases[key[1]] - 1
            if left:
                self._bases[key[1]] = left
            else:
                del self._bases[key[1]]
        return super().pop(key, *default)

    def has_base(self, name: str) -> bool:
        return name in self._bases

class ExpressionWalker:
    """Walks the expressions of one text, checking every call position against
    the policy; its diagnostics gather in :attr:`diags`. :class:`kb.clp.safety.Walker`
    adds the constructs and patterns around the expressions."""

    def __init__(self, path: str, allowed: frozenset[str], functions: frozenset[str],
                 templates: Mapping[str, set[str]]) -> None:
        self.path = path
        self.allowed = allowed
        self.functions = functions
        self.templates = templates      # defined by other files: they may load after this one
        # Templates this text has defined so far, by (module, name). CLIPS reads a
        # fact of a template it does not know yet, or cannot see from the current
        # module, as an ordered fact whose nested lists are function calls.
        self.local: _Templates = _Templates()
        self.module = ""               # the current module; "" until a defmodule names one
        self.modules = {"MAIN"}        # modules known to exist
        self.stretches = 0             # numbers the stretches of text in a module not known for sure
        self.load_time = False         # walking an expression CLIPS evaluates while it loads the file
        self.loops = 1                 # iterations of the literal loop-for-count loops around this point
        self.at_reset = False          # walking what a reset evaluates (deffacts values, default-dynamic)
        self.in_conditions = False     # walking a rule's conditions (the engine's functions allowed)
        self.used_names: set[str] = set()   # names read as a fact or pattern so far (in any module)
        self.run_time_fact = False     # walking a fact CLIPS reads when an action runs, in a module unknown here
        self.diags: list[Diagnostic] = []
        self.calls = 0                 # expressions walked
        self.clock = None              # the check's time budget (None: none)

    def note_used(self, name: str) -> None:
        """``name`` was read as a fact or a pattern: CLIPS refuses a template of
        that name defined later (checked against every module's use: the text's
        first stretch may well be MAIN)."""
        self.used_names.add(name)

    # -- reporting -----------------------------------------------------------
    def syntax(self, line: int, message: str) -> None:
        self.diags.append(Diagnostic(self.path, line, "KB301", message))

    def is_allowed(self, name: str) -> bool:
        base = base_name(name)
        if base in REFUSED_FUNCTIONS:
            return False
        return base in SAFE_FUNCTIONS or name in self.allowed or base in self.allowed or base in self.functions

    def call(self, atom: Atom, ctx: str) -> bool:
        name = base_name(atom.text)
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
        engine_fn = not self.in_conditions and (atom.text in self.allowed or name in self.allowed) \
            and name not in self.functions
        if self.at_reset and (name in RESET_TIME_REFUSED or engine_fn):
            what = "differs from one reset to the next" if name in RESET_TIME_REFUSED else \
                "a function of the engine, which the load trial cannot call"
            self.diags.append(Diagnostic(
                self.path, atom.line, "KB404",
                f"unsafe call to '{name}' ({what}) in {ctx}: CLIPS evaluates this at a reset (rule "
                f"conditions, deffacts, definstances, dynamic defaults), which the load "
                f"trial makes too, and the two must come out the same (move it into a rule action)"))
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
        self.tick()
        first = node.items[0]
        # ((f) ...) is no CLIPS, but look inside; (?i 1 10), ((?f tmpl)) bindings: values are calls
        if isinstance(first, SList) or first.is_variable or first.is_string:
            for item in node.items[0 if isinstance(first, SList) else 1:]:
                self.expr(item, ctx)
            return
        self.call(first, ctx)
        name = base_name(first.text)
        args = node.items[1:]
        if name in MULTIFIELD_JOINERS:
            self.joined(first, args, ctx)
        # The KB's own functions take expressions, whatever the name: only CLIPS's, by exact
        # name, read some arguments as data (a method added to one, KB403, leaves its reading).
        if name in self.functions and name not in CLIPS_FUNCTIONS:
            for item in args:
                if isinstance(item, SList) and item.head == "expand$":
                    # spread into the KB's own function, whose body is checked on its own
                    for inner in item.items[1:]:
                        self.expr(inner, ctx)
                else:
                    self.expr(item, ctx)
        elif name == "assert":
            for fact in args:
                self.fact(fact, ctx)
        elif name in ("modify", "duplicate"):
            if args:
                self.expr(args[0], ctx)
            for spec in args[1:]:
                self.slot_values(spec, ctx)
        elif name in ("make-instance", "active-make-instance"):
            self.instance(args, ctx)
        elif name in INSTANCE_CHANGES:
            if args:
                self.expr(args[0], ctx)
            rest = args[1:]
            if name in INSTANCE_COPIES and rest and isinstance(rest[0], Atom) and rest[0].text == "to":
                for item in rest[1:2]:   # the new instance's name: an expression
                    self.expr(item, ctx)
                rest = rest[2:]
            for spec in rest:
                self.instance_slot_values(spec, ctx)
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
            self.sort(first, args, ctx)
        elif name in ("call-specific-method", "preview-generic"):
            self.generic_by_name(first, args, ctx)
        else:
            for item in args:
                self.expr(item, ctx)

    def tick(self) -> None:
        """One more expression walked: the time budget is looked at every 4096."""
        self.calls += 1
        if self.clock is not None and not self.calls & 4095:
            self.clock.check()

    def joined(self, head: Atom, args: list, ctx: str) -> None:
        """A call of :data:`MULTIFIELD_JOINERS`: each value not written out may
        be a long multifield, whose fields it copies into its result at once."""
        if sum(_joined_values(a) for a in args) > MAX_JOINED:
            self.diags.append(Diagnostic(
                self.path, head.line, "KB401",
                f"unsafe call to '{base_name(head.text)}' in {ctx}: more than {MAX_JOINED} values that are "
                f"not written out (variables or calls) in one call, which copies every field of each at "
                f"once (join them in several calls)"))

    def sort(self, head: Atom, args: list, ctx: str) -> None:
        """``(sort f values...)``: CLIPS calls ``f`` with pairs of the values, past
        any check of a written call, so ``f`` must be a function of the KB (whose
        body is checked) or a plain comparison."""
        if args and isinstance(args[0], Atom) and args[0].is_symbol:
            if self.call(args[0], ctx + " (the function 'sort' calls)") and \
                    base_name(args[0].text) not in self.functions and \
                    base_name(args[0].text) not in SORT_COMPARATORS:
                self.diags.append(Diagnostic(
                    self.path, args[0].line, "KB401",
                    f"unsafe call to 'sort' in {ctx}: it would call '{args[0].text}' with the values; "
                    f"compare with a function of the KB or one of {' '.join(sorted(SORT_COMPARATORS))}"))
        elif args:
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to 'sort' in {ctx}: its first argument must "
                                         f"name the comparison function literally"))
        for item in args[1:]:
            self.expr(item, ctx)

    def generic_by_name(self, head: Atom, args: list, ctx: str) -> None:
        """``(call-specific-method g i args...)``, ``(preview-generic g args...)``:
        CLIPS runs a method of ``g`` (or its parameter queries), so ``g`` must
        be a generic function of the KB named literally, called as if written."""
        name = base_name(head.text)
        if args and isinstance(args[0], Atom) and args[0].is_symbol:
            if self.call(args[0], ctx + f" (the generic function '{name}' calls)") and \
                    base_name(args[0].text) not in self.functions:
                self.diags.append(Diagnostic(
                    self.path, args[0].line, "KB401",
                    f"unsafe call to '{name}' in {ctx}: '{args[0].text}' is no generic function of the KB"))
        else:
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to '{name}' in {ctx}: its first argument must name a "
                                         f"generic function of the KB literally"))
        for item in args[1:]:
            self.expr(item, ctx)

    def random(self, head: Atom, args: list, ctx: str) -> None:
        """``(random lo hi)``: CLIPS divides by ``hi - lo + 1``, which overflows to 0
        over the whole integer range and kills the process (SIGFPE); so the bounds
        must be literal integers less than 2**62 apart."""
        for item in args:
            self.expr(item, ctx)
        if not args:
            return
        ints = [int(a.text) for a in args if isinstance(a, Atom) and a.is_symbol and INTEGER.fullmatch(a.text)]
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
            lits = [int(b.text) for b in bounds if isinstance(b, Atom) and b.is_symbol and INTEGER.fullmatch(b.text)]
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
                                         f"unsafe call to '{base_name(name)}' in {ctx}: CLIPS reads its string "
                                         f"as a fact and calls the functions in it, so it must be one "
                                         f"literal string (or use 'assert')"))
            return
        literal = args[0]
        fact, problem = string_fact(literal)
        if fact is None:
            self.diags.append(Diagnostic(self.path, literal.line, "KB401",
                                         f"unsafe call to '{base_name(name)}' in {ctx}: cannot read its "
                                         f"string as a fact ({problem})"))
            return
        # CLIPS reads the string when the action runs, in the module current
        # then (the firing rule's, or a deffunction's caller's): a template this
        # text defined may not be visible there, so its slots count as unknown
        outer, self.run_time_fact = self.run_time_fact, True
        try:
            self.fact(fact, f"{ctx} (the fact '{base_name(name)}' reads)")
        finally:
            self.run_time_fact = outer

    def format(self, head: Atom, args: list, ctx: str) -> None:
        """``(format name "control" args...)``: the control string must pass
        :func:`format_problem`; a literal one is checked here, one held by a
        variable is checked by the engine when the call runs (a call that makes
        it is refused: the engine reads it before CLIPS's format does)."""
        for item in args:
            self.expr(item, ctx)
        if len(args) < 2:
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to 'format' in {ctx}: it needs a logical name and a "
                                         f"control string"))
            return
        control = args[1]
        if isinstance(control, Atom) and control.is_variable and not control.text.startswith("$"):
            # checked at run time, before CLIPS's format evaluates the logical
            # name: an expression there could bind the variable anew
            if not isinstance(args[0], Atom):
                self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                             f"unsafe call to 'format' in {ctx}: with a control string held by "
                                             f"a variable, the logical name must be a name or a variable (an "
                                             f"expression there runs after the string is checked, and could "
                                             f"change it)"))
            return
        if not (isinstance(control, Atom) and control.is_string):
            self.diags.append(Diagnostic(self.path, head.line, "KB401",
                                         f"unsafe call to 'format' in {ctx}: its control string must be "
                                         f"literal or a variable (CLIPS's format overflows a buffer on long "
                                         f"fields, so the string is checked)"))
            return
        problem = format_problem(unquote(control.text))
        if problem:
            self.diags.append(Diagnostic(self.path, control.line, "KB401",
                                         f"unsafe call to 'format' in {ctx}: {problem}"))

    def slot_values(self, spec, ctx: str) -> None:
        """``(slot-name value...)``: the name is data, the values are
        expressions. A list in the name's place is checked as an expression:
        CLIPS evaluates one there for an instance (it must give a slot name),
        and refuses one for a fact, which is no reason to let it through."""
        if isinstance(spec, SList):
            if spec.items and isinstance(spec.items[0], SList):
                self.expr(spec.items[0], ctx)
            for item in spec.items[1:]:
                self.expr(item, ctx)
        else:
            self.expr(spec, ctx)

    def instance_slot_values(self, spec, ctx: str) -> None:
        """``(slot-name value...)`` of an instance made or changed (:meth:`slot_values`)."""
        self.slot_values(spec, ctx)

    def fact(self, fact, ctx: str) -> None:
        """An asserted or deffacts fact: template slots, or ordered fields where lists are calls."""
        if not isinstance(fact, SList) or not fact.items:
            self.expr(fact, ctx)
            return
        name = fact.head
        if name is None:
            self.expr(fact, ctx)
            return
        module, base = (name.rsplit("::", 1)[0].split("::")[-1], base_name(name)) if "::" in name \
            else (self.module, name)
        self.note_used(base)
        if (module, base) in self.local and not self.load_time and not self.run_time_fact:
            for spec in fact.items[1:]:
                self.slot_values(spec, ctx)
            return
        # A template of another file, of another module or defined further down
        # this text is no template yet when CLIPS reads this fact, if that file
        # loads later or the module does not import it: then CLIPS reads an
        # ordered fact and calls the nested lists. So each nested list is read
        # both ways: as a call when its head is a CLIPS function, else as a slot.
        elsewhere = base in self.templates or self.local.has_base(base)
        if self.run_time_fact and elsewhere:
            why_unknown = (f"CLIPS reads this string when the action runs, in the module current then, "
                           f"which may not see template '{base}': rename the slot or use 'assert'")
        for item in fact.items[1:]:
            if isinstance(item, SList) and item.head is not None:
                head = base_name(item.head)
                if self.is_allowed(item.head):
                    self.expr(item, ctx)
                elif head in CLIPS_FUNCTIONS:
                    # CLIPS may call it: refuse, but say how to make it a slot
                    if self.run_time_fact and elsewhere:
                        why = why_unknown
                    elif elsewhere:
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
            self.instance_slot_values(spec, ctx)
