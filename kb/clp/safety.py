"""The safety check of CLIPS text: :func:`check_clp`, run before any text reaches CLIPS.

CLIPS cannot switch off ``system``, ``open``, ``remove``, ``eval``, ``build``,
``load`` and their friends, and a ``defglobal`` value, a slot ``default``, a
``(test ...)`` CE or a ``:``/``=`` constraint may call them while a file is
being loaded or a fact asserted. So the text is parsed here (strings with
escapes, ``;`` comments, nested parentheses, ``?var``/``$?var``, the ``&``,
``|``, ``~`` connectives and ``:``/``=`` constraints), the constructs are walked,
and every **call position** must name

- a function of :data:`kb.clp.policy.SAFE_FUNCTIONS` (side-effect-free CLIPS functions, the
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

The decisions behind the refusals are in :mod:`kb.clp.policy`.

The check of one text has a time budget (:data:`CHECK_SECONDS`): past it the
text is refused with ``KB311`` (measured: about 4 s a MiB of plain facts on a
busy machine, so the largest file allowed, 32 MiB, is checked in about two
minutes).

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
import time
from typing import Iterable, Mapping

from ..errors import Diagnostic, UnsafeRuleError
from .definitions import builtin_definitions, definitions_in, sound_template, template_slot_names
from .conditions import engine_allowed_in, global_binds
from .expressions import ExpressionWalker
from .grammar import CONSTRUCTS, grammar_problems
from .hidden import hidden_constructs, nested_constructs, unreadable_constructs
from .policy import CLIPS_FUNCTIONS, REFUSED_FUNCTIONS
from .reader import Atom, ClpTooLarge, SList, base_name
from .recursion import recursion_diagnostics
from .reset_reach import reset_call_diagnostics
from .texts import ReadText, gc_paused

__all__ = ["check_clp", "check_read", "assert_safe", "Walker", "CHECK_SECONDS", "OutOfTime", "Clock"]

log = logging.getLogger(__name__)

_CE_KEYWORDS = frozenset({"not", "and", "or", "exists", "forall", "logical"})

#: System messages whose handler takes CLIPS's internal slot-change list as its
#: argument (modify-instance and duplicate-instance send them): no handler of the KB
_SYSTEM_SLOT_MESSAGES = frozenset({"direct-modify", "message-modify", "direct-duplicate", "message-duplicate"})


#: seconds the safety check of one text may take (the whole built-in KB takes
#: well under one; 32 MiB of plain facts, the most a file may hold, about 80)
CHECK_SECONDS = 300.0


class OutOfTime(Exception):
    """The safety check ran past its time budget (``KB311``)."""


class Clock:
    """The time budget of one check (or of several sharing it): :meth:`check`
    raises :class:`OutOfTime` past it."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        self.deadline = time.monotonic() + seconds

    def check(self) -> None:
        if time.monotonic() > self.deadline:
            raise OutOfTime


_Clock = Clock


class Walker(ExpressionWalker):
    """The construct walk: each construct's parts, the patterns of rules, and
    the expressions in them (:class:`ExpressionWalker`)."""

    # -- patterns ---------------------------------------------------------------
    def ce(self, node, ctx: str) -> None:
        """A conditional element of a rule's left-hand side."""
        if not isinstance(node, SList):
            return
        head = node.head
        if head == "test":
            for item in node.items[1:]:
                self.condition(item, ctx.replace("pattern", "test CE"))
        elif head in _CE_KEYWORDS:
            for item in node.items[1:]:
                self.ce(item, ctx)
        else:
            if head is not None:  # a pattern of a template not yet defined makes it an ordered one
                self.note_used(base_name(head))
            self.pattern(node, ctx)

    def condition(self, node, ctx: str, engine_allowed: bool = True) -> None:
        """An expression of a rule condition (a ``test`` CE, a constraint);
        ``engine_allowed``: False where the engine's functions may not be
        called even when the rule's conditions allow them (a ``=`` constraint,
        whose value is bound and passed on)."""
        for bind in global_binds(node):
            self.diags.append(Diagnostic(
                self.path, bind.line, "KB401",
                f"unsafe call to 'bind' of the global '{bind.items[1].text}' in {ctx}: CLIPS cannot change a "
                f"global while it matches patterns and ends the process (a system error); bind it in a "
                f"deffunction the condition calls, or in a rule action"))
        outer = self.in_conditions
        self.in_conditions = outer and engine_allowed
        try:
            self.expr(node, ctx)
        finally:
            self.in_conditions = outer

    def pattern(self, node: SList, ctx: str) -> None:
        """Data, except what follows a ``:`` (predicate) or ``=`` (return value) constraint."""
        items = node.items
        for i, item in enumerate(items):
            if isinstance(item, SList):
                prev = items[i - 1] if i else None
                if isinstance(prev, Atom) and prev.is_symbol and prev.text in (":", "="):
                    # a '=' constraint's value is what the slot must hold, bound to the
                    # pattern's variable and so passed on: no engine function there
                    self.condition(item, ctx + f" ('{prev.text}' constraint)", prev.text == ":")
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
        name = base_name(items[1].text)
        if kind in ("deffunction", "defgeneric", "defmethod") and name in REFUSED_FUNCTIONS:
            self.diags.append(Diagnostic(self.path, items[1].line, "KB403",
                                         f"{kind} '{name}' would redefine the refused function '{name}'"))
        elif kind in ("defgeneric", "defmethod") and name in CLIPS_FUNCTIONS:
            # CLIPS sends every later call of the name to the methods, and
            # override-next-method hands the system function arguments made at
            # run time, past the checks that read the written call
            self.diags.append(Diagnostic(self.path, items[1].line, "KB403",
                                         f"{kind} '{name}' would overload the CLIPS function '{name}' "
                                         f"(choose a name of your own)"))
        elif kind == "defmessage-handler" and len(items) > 2 and isinstance(items[2], Atom) \
                and items[2].text in _SYSTEM_SLOT_MESSAGES:
            # the system handler takes its argument as CLIPS's own list of slot
            # changes, unchecked: an around or before handler hands it any
            # value (override-next-handler 12345), which CLIPS reads as a pointer
            self.diags.append(Diagnostic(self.path, items[2].line, "KB403",
                                         f"defmessage-handler '{items[2].text}' of class '{name}' would handle "
                                         f"a message CLIPS's own handler takes internal data with (handle "
                                         f"'init', 'put-<slot>' or a message of your own instead)"))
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
        engine_ok = engine_allowed_in([item for item in lhs if isinstance(item, SList)
                                       and item.head != "declare"], self.functions)
        for item in lhs:
            if isinstance(item, SList) and item.head == "declare":
                for decl in item.items[1:]:
                    if isinstance(decl, SList):
                        for v in decl.items[1:]:
                            self.loading(v, f"rule '{name}' {decl.head or 'declaration'}")
            elif isinstance(item, SList):
                # matched as facts come, the first at the reset
                self.at_reset, self.in_conditions = True, engine_ok
                try:
                    self.ce(item, f"rule '{name}' pattern")
                finally:
                    self.at_reset = self.in_conditions = False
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
                and name not in self.used_names and sound_template(node):
            self.local[(self.module, name)] = template_slot_names(node)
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
        # a handler runs at a reset only when the reset reaches it (the
        # instances of definstances, a deletion): reset_call_diagnostics decides
        self._body(node, 3, f"message handler '{name} {hname}'")

    def c_defgeneric(self, node: SList, name: str) -> None:
        pass

    def c_defmodule(self, node: SList, name: str) -> None:
        pass


def check_clp(text: str, path: str = "<input>", allowed: Iterable[str] = frozenset(),
              deffunctions: Iterable[str] = frozenset(), *,
              templates: Mapping[str, Iterable[str]] | None = None,
              present: Iterable[str] = frozenset(), every_handler_at_reset: bool = False) -> list[Diagnostic]:
    """Every unsafe call and syntax problem of CLIPS ``text``, as diagnostics.

    ``allowed``: the registered Python functions; ``deffunctions``: functions
    defined by the other files of the KB; ``templates``: template name → slot
    names defined elsewhere (the built-in rule templates are always among
    them). A slot of a template defined elsewhere that is named like a refused
    function (``load``, ``open``) is refused, since CLIPS calls it should this
    text load first; the message says so. ``present``: templates that exist,
    seen from the current module, before ``text`` is read (those of an
    engine's loaded KB, for text typed at its shell): their slots are slots.
    ``every_handler_at_reset``: count every message handler of ``text`` as
    code a reset runs (text added to an engine, whose instances and
    definstances the check does not see).
    An empty list means the text may be given to CLIPS. Never raises on bad
    text: a syntax error comes back as a ``KB301`` diagnostic.

    >>> [d.code for d in check_clp('(defglobal ?*x* = (eval "(system \\\\"ls\\\\")"))')]
    ['KB401']
    """
    return check_read(ReadText(text), path, allowed, deffunctions, templates=templates, present=present,
                      every_handler_at_reset=every_handler_at_reset)


def check_read(read: ReadText, path: str = "<input>", allowed: Iterable[str] = frozenset(),
               deffunctions: Iterable[str] = frozenset(), *,
               templates: Mapping[str, Iterable[str]] | None = None,
               present: Iterable[str] = frozenset(), every_handler_at_reset: bool = False,
               clock: "_Clock | None" = None) -> list[Diagnostic]:
    """:func:`check_clp` of a text already read (:class:`~kb.clp.texts.ReadText`);
    ``clock``: the time budget it shares with others (else one of its own)."""
    with gc_paused():
        return _check_read(read, path, allowed, deffunctions, templates, present, every_handler_at_reset,
                           clock or _Clock(CHECK_SECONDS))


def _check_read(read: ReadText, path: str, allowed, deffunctions, templates, present,
                every_handler_at_reset: bool, clock: "_Clock") -> list[Diagnostic]:
    text, items, exc = read.text, read.items, read.error
    if items is None:
        # where the reader stops, CLIPS's scanner may read on differently: every
        # construct keyword CLIPS's error recovery could reach is named as well
        # (not in a text too large to read on: it is refused whole)
        if isinstance(exc, ClpTooLarge):
            return [Diagnostic(path, exc.line, "KB301", exc.message)]
        return [Diagnostic(path, exc.line, "KB301", exc.message)] + [
            Diagnostic(path, line, "KB405", f"construct keyword '{keyword}' after a '(' inside text the "
                                            f"check cannot read: after a parse error CLIPS's load could "
                                            f"read it as a construct of its own and run it")
            for line, keyword in unreadable_constructs(text)]
    try:
        clock.check()
        nested = list(nested_constructs(items))
        found = _check_items(items, path, allowed, deffunctions, templates, present, clock, nested)
        clock.check()
        found += recursion_diagnostics([(path, read.graph())])
        clock.check()
        found += reset_call_diagnostics([(path, items)], allowed, every_handler=every_handler_at_reset,
                                        graphs=[read.graph(every=True)], roots=[read.reset_calls()])
        clock.check()
        return _hidden_construct_diagnostics(text, nested, path, found) + found
    except OutOfTime:
        return [Diagnostic(path, None, "KB311", f"the safety check of this file took more than its time "
                                                f"budget of {clock.seconds:g} s; it is refused (split it "
                                                f"into smaller files)")]
    except Exception as exc:  # a bug of the check itself must refuse, never let text through
        log.error("the safety check failed on %s: %r", path, exc)
        return [Diagnostic(path, None, "KB301", f"the text could not be checked ({type(exc).__name__}); "
                                                f"it is refused")]


def _hidden_construct_diagnostics(text: str, nested: list, path: str, found: list[Diagnostic]) -> list[Diagnostic]:
    """KB405 for a '(' + construct keyword inside a construct, in a string or a
    comment, where CLIPS's error recovery would still find it. A line ``found``
    already refuses (a ``build`` of a construct's text, say) needs no second word."""
    listed = set(nested)
    refused_lines = {d.line for d in found}
    out: list[Diagnostic] = []
    for line, keyword in hidden_constructs(text):
        # one word per line and keyword (a string can hold millions of them)
        if (line, keyword) not in listed and line not in refused_lines:
            listed.add((line, keyword))
            out.append(Diagnostic(path, line, "KB405",
                                  f"construct keyword '{keyword}' after a '(' inside a construct, in a string "
                                  f"or comment: after a parse error CLIPS's load could read it as a construct "
                                  f"of its own and run it"))
    return out


def _check_items(items: list, path: str, allowed, deffunctions, templates, present,
                 clock: "_Clock | None", nested: list) -> list[Diagnostic]:
    early: list[Diagnostic] = []
    for line, keyword in nested:
        early.append(Diagnostic(path, line, "KB405",
                                f"construct keyword '{keyword}' opens a list inside another construct or "
                                f"expression: CLIPS's error recovery could read it as a construct of "
                                f"its own and run it"))
    for line, kind, message in grammar_problems(items):
        early.append(Diagnostic(path, line, "KB406", f"{message} (CLIPS's grammar refuses this {kind})"))
    own = definitions_in(items)
    known_templates: dict[str, set[str]] = {k: set(v) for k, v in builtin_definitions().templates.items()}
    for k, v in (templates or {}).items():
        known_templates.setdefault(base_name(k), set()).update(v)
    w = Walker(path, frozenset(allowed), frozenset(base_name(f) for f in deffunctions) | own.functions,
                known_templates)
    for name in present:
        w.local[("", base_name(name))] = known_templates.get(base_name(name), set())
    w.clock = clock
    for item in items:
        if clock is not None:
            clock.check()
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
