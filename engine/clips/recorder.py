"""The firing recorder: records of rule firings taken from CLIPS's own callbacks.

CLIPS calls back, inside ``Run``, before each rule's actions (with the
activation: the rule and its basis), and for every fact it asserts or retracts
(a ``modify`` is a retraction and an assertion of the same index). The
recorder builds each :class:`Firing` from those calls alone, reading the facts
from CLIPS's C structs at the moment of the change, so the values are exact
(types, quotes and newlines in strings included) and nothing a rule prints is
ever read as a record: a rule's output is output.

* **matched** facts are read when the rule is about to fire, from the
  activation's basis (CLIPS's own text of it, ``f-1,f-2,*``: a ``*`` is a
  ``not``/``exists`` pattern, left out);
* **asserted** facts are read as CLIPS asserts them, **retracted** ones as it
  retracts them (or from the dict read earlier: a fact never changes in place).

The fact callbacks are on for the environment's whole life (they keep the
index of its fact list, :attr:`FactList.live`); the rule callbacks only while a
recorded run goes on. During that run ``stdout``, ``stdwrn`` and ``stderr`` go
into C string builders (``OpenStringBuilderDestination``, a CLIPS function
clipspy does not wrap) with the engine's Python routers out of the way, so
CLIPS writes a rule's text in C; Python takes it once per firing, in order.
The ``stdin`` router is taken out of the way too unless a loaded construct can
read the terminal (:func:`calls_read`).

The agenda runs in one ``Run``, so ``(halt)`` stops a recorded run as it stops
any; a run that must end early (a Python function raised, the time budget
ran out) is stopped after the current firing with ``SetHaltRules``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable

from ..errors import EngineError
from . import _capi
from ._capi import ffi, lib
from .blame import firing_rule
from .facts import find_fact

__all__ = ["AVAILABLE", "Firing", "Recorder", "Destinations", "calls_read", "record_run"]

AVAILABLE = _capi.STRING_BUILDERS and _capi.CALLBACKS

# Python routers that would otherwise be asked about every piece of output: the
# engine's own two and clipspy's error router; the engine's stdin router is
# added when nothing loaded can read the terminal.
ROUTERS = (b"cellsup-capture", b"cellsup-errors", b"python-error-router")
INPUT_ROUTER = b"cellsup-input"
_NAMES = (b"stdout", b"stdwrn", b"stderr")
_OUTPUT = ("stdout", "stdwrn", "stderr")
# Initial size of each string builder: CLIPS grows one to exactly the size it
# needs, so a text beyond it is copied on every write; a firing rarely prints
# more than a few kB.
STEP_BUFFER = 1 << 16
_HOOK = b"cellsup-record"

# functions that read the terminal, or run text that may (a construct built or
# loaded at run time, a command file)
READERS = frozenset({"read", "readline", "read-number", "get-char", "peek-char", "eval", "build", "load",
                     "load*", "batch", "batch*", "bload", "restore"})
# a quick test first, a superset of the calls (a comment may stand between the
# '(' and the name): the tokens decide
READ_RE = re.compile("|".join(re.escape(n) for n in sorted(READERS)))
#: a fact of an activation's basis as CLIPS writes it (an instance matched is "[name]")
_FACT_ITEM = re.compile(r"f-[0-9]+")


def _calls(text: str, names: frozenset[str]) -> bool:
    """True when CLIPS text calls one of ``names`` in code (not in a comment or a string)."""
    from kb.clp import ClpSyntaxError, tokenize

    try:
        tokens = [value for _, value, _ in tokenize(text)]
    except ClpSyntaxError:
        return True  # text the checker cannot read: assume the worst
    return any(a == "(" and b.rpartition("::")[2] in names for a, b in zip(tokens, tokens[1:]))


def calls_read(text: str) -> bool:
    """True when CLIPS text can read the terminal: it calls ``read``,
    ``readline`` and the like, or runs text (``eval``, ``build``, ``load``...).

    >>> calls_read('(defrule r => (printout t "(read)" crlf))'), calls_read("(defrule r => (bind ?x (readline)))")
    (False, True)
    """
    return bool(READ_RE.search(text)) and _calls(text, READERS)


class Destinations:
    """``stdout``/``stdwrn``/``stderr`` of one environment written into C string
    builders for as long as the ``with`` block lasts; the Python routers
    ``routers`` are off."""

    def __init__(self, env_ptr, size: int, routers: tuple[bytes, ...] = ROUTERS):
        self.env_ptr = env_ptr
        self.size = size
        self.routers = routers
        self.builders: list = []

    def __enter__(self) -> "Destinations":
        e = self.env_ptr
        for name in self.routers:
            lib.DeactivateRouter(e, name)
        try:
            for name in _NAMES:
                sb = lib.CreateStringBuilder(e, self.size)
                self.builders.append(sb)
                if not _capi.open_string_builder(e, name, sb):
                    raise RuntimeError(f"CLIPS refused a string destination for {name.decode()}")
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def take(self, which: int) -> str:
        """What was written to destination ``which`` (0 stdout, 1 stdwrn, 2 stderr)
        since the last take; the builder is emptied."""
        sb = self.builders[which]
        n = sb.length
        if not n:
            return ""
        text = ffi.string(sb.contents, n).decode("utf-8", "replace")
        lib.SBReset(sb)
        return text

    def flush(self, output: Callable[[str, str], None]) -> None:
        """Hand what the destinations hold to ``output(name, text)``, stdout first."""
        for which, name in enumerate(_OUTPUT):
            if self.builders[which].length:
                output(name, self.take(which))

    def __exit__(self, *exc) -> None:
        e = self.env_ptr
        for name in _NAMES[:len(self.builders)]:
            _capi.close_string_builder(e, name)
        for sb in self.builders:
            lib.SBDispose(sb)
        self.builders = []
        for name in self.routers:
            lib.ActivateRouter(e, name)


# ---------------------------------------------------------------------------
# Records


@dataclass
class Firing:
    """One rule firing: which rule, on which facts, concluding what.

    ``matched`` are the facts of the activation's basis in pattern order (a
    ``not``/``exists`` pattern has no fact and is left out); ``asserted`` and
    ``retracted`` are what the rule's actions did (a ``modify`` shows up in
    both, with the same index). Facts are dicts as :meth:`Engine.facts` gives.
    """

    rule: str
    matched: list[dict] = field(default_factory=list)
    asserted: list[dict] = field(default_factory=list)
    retracted: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"rule": self.rule, "matched": self.matched, "asserted": self.asserted,
                "retracted": self.retracted}


class Recorder:
    """The firing records of one environment, made from CLIPS's callbacks.

    ``read(ptr)`` gives the dict of the fact at a C pointer (read once: the
    fact list's :meth:`~engine.clips.facts.FactList.read`); ``live`` is the
    index -> C fact map of the facts in the fact list (kept by the fact list's
    own callbacks, which call :meth:`asserted` and :meth:`retracted`);
    ``firings`` receives the records.
    """

    def __init__(self, env_ptr, read: Callable, live: dict[int, Any], out: list):
        self.env_ptr = env_ptr
        self.read = read
        self.live = live
        self.firings = out
        self.current: Firing | None = None   # the firing of the running rule (recorded runs only)
        self.may_read = False                # a loaded construct can read the terminal
        self.errors: list[BaseException] = []
        self._text = None
        self._run: tuple | None = None      # (destinations, output, stop) of the recorded run going on
        self._before = ffi.callback(_capi.RULE_FIRES, self._fire, onerror=self._failed)
        self._after = ffi.callback(_capi.RULE_FIRES, self._fired, onerror=self._failed)

    # -- fact changes (called by the fact list's callbacks) ----------------------------

    def asserted(self, index: int, ptr) -> None:
        firing = self.current
        if firing is not None:
            firing.asserted.append(self.read(ptr))

    def retracted(self, index: int, ptr) -> None:
        firing = self.current
        if firing is not None:
            firing.retracted.append(self.read(ptr))

    def close(self) -> None:
        self.current = None

    def lookup(self, index: int) -> dict:
        """The dict of fact ``index`` as it is now."""
        ptr = self.live.get(index)
        if ptr is None:
            ptr = find_fact(self.env_ptr, index)
            if ptr is None:
                return {"__index": index}
        return self.read(ptr)

    # -- rule firings --------------------------------------------------------------------

    def _fire(self, env, act, context) -> None:
        """Before a rule's actions: a new record, with its basis read now."""
        rule = firing_rule(env, act)   # module-qualified outside MAIN, as rules_by_file names it
        sb = self._text
        lib.SBReset(sb)
        lib.ActivationPPForm(act, sb)
        # CLIPS's text of the activation: "<salience> <rule>: f-1,f-2,*" (a
        # rule's name holds no space)
        basis = ffi.string(sb.contents, sb.length).decode().partition(": ")[2]
        lookup = self.lookup
        # an instance matched is written "[name]", and a name may hold commas and brackets:
        # only items that are a fact's index whole are read (never a failure of the run)
        firing = Firing(rule, [lookup(int(item[2:])) for item in basis.split(",") if _FACT_ITEM.fullmatch(item)])
        self.firings.append(firing)
        self.current = firing

    def _fired(self, env, act, context) -> None:
        """After a rule's actions: its output handed on; the run stops here if it must."""
        self.current = None
        dest, output, stop = self._run
        dest.flush(output)
        if stop():
            _capi.set_halt_rules(self.env_ptr, True)

    def _failed(self, kind, value, tb) -> None:
        self.errors.append(value)
        _capi.set_halt_rules(self.env_ptr, True)

    def run(self, env, limit: int | None, output: Callable[[str, str], None],
            stop: Callable[[], bool]) -> int:
        """Run the agenda (up to ``limit`` firings) recording each firing;
        ``output(name, text)`` receives what the rules wrote, per firing and
        logical name; ``stop()`` says, after each firing, that the run must end
        there (a Python callback raised)."""
        e = self.env_ptr
        if limit is not None and limit < 0:      # CLIPS's (run -1): no limit
            limit = None
        if limit == 0:
            return 0
        routers = ROUTERS if self.may_read else ROUTERS + (INPUT_ROUTER,)
        self.errors.clear()
        with Destinations(e, STEP_BUFFER, routers) as dest:
            self._run = (dest, output, stop)
            self._text = lib.CreateStringBuilder(e, 256)
            added = []
            try:
                for kind, hook in (("BeforeRuleFires", self._before), ("AfterRuleFires", self._after)):
                    if not _capi.add_hook(e, kind, _HOOK, hook):
                        raise EngineError("CLIPS refused the firing recorder's callbacks")
                    added.append(kind)
                fired = lib.Run(e, -1 if limit is None else limit)
            finally:
                for kind in added:
                    _capi.remove_hook(e, kind, _HOOK)
                self.current = None
                lib.SBDispose(self._text)
                self._text = self._run = None
                dest.flush(output)     # what came after the last firing
        if self.errors:
            exc = self.errors[0]
            self.errors.clear()
            raise EngineError(f"the firing recorder failed: {type(exc).__name__}: {exc}") from exc
        return fired


def record_run(env, rec: Recorder, limit: int | None, output: Callable[[str, str], None],
               stop: Callable[[], bool]) -> int:
    """:meth:`Recorder.run` of ``env``'s agenda."""
    return rec.run(env, limit, output, stop)
