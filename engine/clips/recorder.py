"""The firing recorder: records of rule firings from CLIPS's own watch trace, captured at C speed.

CLIPS 6.4 reports an activation's basis at firing time only in its
``(watch rules)`` trace, and what a rule's actions asserted and retracted only
in its ``(watch facts)`` trace. Routing that trace through a Python router costs
two Python callbacks per printed token (a fact prints as a dozen tokens), which
was most of the cost of a recorded diagnosis. Instead, while a recorded run is
going on, the engine points CLIPS's ``stdout``, ``stdwrn`` and ``stderr`` at
CLIPS's own string-builder destinations (``OpenStringBuilderDestination``, a C
function of the CLIPS library that clipspy does not wrap, called through
``ctypes``) and takes its Python routers out of the way, so the whole trace is
written in C; Python reads it once per rule firing.

The facts of a record come from CLIPS itself wherever they can (exact values
and types):

* **matched** facts are read before the rule fires: the engine runs one
  activation at a time and reads the basis of the activation about to fire;
* **asserted** facts are read from the fact list right after the firing;
* **retracted** facts are read from the held (``RetainFact``) C fact.

The printed trace is parsed only for what no longer exists when it is read: a
fact a firing asserted and retracted again, or an earlier version of a fact the
same firing modified twice. That text parse takes a string to end at a quote
followed by a space, a parenthesis or the end of the line (CLIPS prints strings
in the trace without escaping), so such a fact whose string slot contains a
quote can be recorded split.

A ``(halt)`` in a rule cannot be seen when running one activation at a time
(CLIPS clears the halt flag when ``Run`` returns), so when a loaded construct
can call ``halt`` the engine runs the agenda in one ``Run`` and reads the trace
afterwards: the Python-asserted facts are then read before the run, and a fact
a rule modifies is read back from the trace for its earlier versions.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable

from . import _capi
from ._capi import ffi, lib
from .facts import find_fact
from .messages import split_trace, trace_tokens

__all__ = ["AVAILABLE", "Firing", "Recorder", "Destinations", "calls_halt", "record_run"]

AVAILABLE = _capi.STRING_BUILDERS

# Python routers that would otherwise be asked about every trace token: the
# engine's own two and clipspy's error router.
ROUTERS = (b"cellsup-capture", b"cellsup-errors", b"python-error-router")
_NAMES = (b"stdout", b"stdwrn", b"stderr")
# Initial sizes: CLIPS grows a string builder to exactly the size it needs, so
# a text beyond the initial size is copied on every write; one firing rarely
# prints more than a few kB, a whole run (the halt-capable mode) much more.
STEP_BUFFER = 1 << 16
RUN_BUFFER = 1 << 22

HALT_RE = re.compile(r"\(\s*halt[\s)]")


def calls_halt(text: str) -> bool:
    """True when CLIPS text calls ``(halt)`` (in code: not in a comment or a string).

    >>> calls_halt('; (halt)\\n(defrule r => (printout t "(halt)" crlf))'), calls_halt("(defrule r => (halt))")
    (False, True)
    """
    if not HALT_RE.search(text):
        return False
    from kb.clp import ClpSyntaxError, tokenize

    try:
        tokens = [value for _, value, _ in tokenize(text)]
    except ClpSyntaxError:
        return True  # text the checker cannot read: assume the worst
    return any(a == "(" and b.rpartition("::")[2] == "halt" for a, b in zip(tokens, tokens[1:]))


class Destinations:
    """``stdout``/``stdwrn``/``stderr`` of one environment written into C string
    builders for as long as the ``with`` block lasts; the Python routers are off."""

    def __init__(self, env_ptr, size: int):
        self.env_ptr = env_ptr
        self.size = size
        self.builders: list = []

    def __enter__(self) -> "Destinations":
        e = self.env_ptr
        for name in ROUTERS:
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

    def __exit__(self, *exc) -> None:
        e = self.env_ptr
        for name in _NAMES[:len(self.builders)]:
            _capi.close_string_builder(e, name)
        for sb in self.builders:
            lib.SBDispose(sb)
        self.builders = []
        for name in ROUTERS:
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
    """The facts an engine's firing records are made of, and the records.

    Every fact the recorder has seen (asserted from Python, or by a rule in a
    recorded run) is held with ``RetainFact`` in :attr:`ptrs` until its
    retraction is seen, so that it can be read when a firing matches or
    retracts it; a fact is turned into a dict only then (:attr:`known` caches
    the dict of a fact's current version). :meth:`close` gives the holds back;
    it must run before the environment is destroyed.

    ``read(ptr)`` gives the dict of the fact at a C pointer; ``parse(index,
    tokens, base)`` the dict of a printed fact (``base``: the version before a
    modify, whose unchanged slots CLIPS prints as ``...``).
    """

    def __init__(self, env_ptr, read: Callable, parse: Callable, out: list):
        self.env_ptr = env_ptr
        self.read = read
        self.parse = parse
        self.firings = out
        self.ptrs: dict[int, Any] = {}
        self.known: dict[int, dict] = {}
        self.halt_possible = False

    # -- holds ---------------------------------------------------------------------

    def hold(self, index: int, ptr) -> None:
        """Keep the fact at ``ptr`` readable until its retraction is seen."""
        self.known.pop(index, None)
        lib.RetainFact(ptr)
        old = self.ptrs.pop(index, None)
        if old is not None:
            lib.ReleaseFact(old)
        self.ptrs[index] = ptr

    def forget(self, index: int) -> None:
        self.known.pop(index, None)
        ptr = self.ptrs.pop(index, None)
        if ptr is not None:
            lib.ReleaseFact(ptr)

    def close(self) -> None:
        """Release every held fact (CLIPS can then free the retracted ones)."""
        ptrs, self.ptrs = self.ptrs, {}
        self.known = {}
        for ptr in ptrs.values():
            lib.ReleaseFact(ptr)

    def lookup(self, index: int) -> dict:
        """The dict of fact ``index`` as it is now (cached)."""
        fact = self.known.get(index)
        if fact is None:
            ptr = self.ptrs.get(index)
            if ptr is None:
                ptr = find_fact(self.env_ptr, index)
                if ptr is None:
                    return {"__index": index}
            fact = self.known[index] = self.read(ptr)
        return fact

    def _tail(self):
        """A held fact still in the fact list, as late in it as known (new facts
        come after it), or NULL for the start of the list."""
        for index in reversed(self.ptrs):
            ptr = self.ptrs[index]
            if lib.FactExistp(ptr):
                return ptr
        return ffi.NULL

    # -- running ---------------------------------------------------------------------

    def run(self, env, limit: int | None, output: Callable[[str, str], None],
            stop: Callable[[], bool]) -> int:
        """Run the agenda (up to ``limit`` firings) with the trace captured;
        ``output(name, text)`` receives what was not trace, per logical name;
        ``stop()`` says, after each firing, that the run must end there (a
        Python callback raised)."""
        e = env._env
        whole = self.halt_possible
        fired = 0
        if limit is not None and limit < 0:      # CLIPS's (run -1): no limit
            limit = None
        with Destinations(e, RUN_BUFFER if whole else STEP_BUFFER) as dest:
            if whole:
                for index in list(self.ptrs):
                    self.lookup(index)
                # one piece of stdout per firing, cut by CLIPS itself after each: the
                # firing's FIRE line is the first line of its piece, so text a rule
                # prints that looks like a trace line is never taken for one
                pieces: list[str] = []
                hook = _capi.FIRED(lambda _env, _act, _ctx: pieces.append(dest.take(0)))
                added = _capi.add_after_rule_fires(e, b"cellsup-trace", hook)
                try:
                    fired = lib.Run(e, -1 if limit is None else limit)
                finally:
                    if added:
                        _capi.remove_after_rule_fires(e, b"cellsup-trace")
                tail = dest.take(0)
                self._take(dest, output, pieces + [tail] if added else None)
            else:
                act_text = lib.CreateStringBuilder(e, 256)
                try:
                    while limit is None or fired < limit:
                        act = lib.GetNextActivation(e, ffi.NULL)
                        if act != ffi.NULL:
                            # the basis of the activation about to fire, read
                            # before its actions change it
                            lib.SBReset(act_text)
                            lib.ActivationPPForm(act, act_text)
                            _, _, basis = ffi.string(act_text.contents).decode().partition(": ")
                            for item in basis.split(","):
                                if item.startswith("f-"):
                                    self.lookup(int(item[2:]))
                        if lib.Run(e, 1) == 0:
                            break
                        fired += 1
                        if self._take(dest, output) or stop():
                            break
                finally:
                    lib.SBDispose(act_text)
        return fired

    def _take(self, dest: Destinations, output: Callable[[str, str], None],
              pieces: list[str] | None = None) -> bool:
        """Turn what the destinations hold into records and output; True when
        CLIPS stopped on an error (the run stops there). ``pieces``: a whole
        run's stdout cut after each firing (the last one: what came after them)."""
        if pieces is not None:
            events, other = [], []
            for number, piece in enumerate(pieces):
                if number == len(pieces) - 1:  # after the last firing: no trace line there
                    other.append(piece)
                    continue
                got, said = split_trace(piece, one_firing=True)
                events += got
                other += said
            other = [piece for piece in other if piece]
            if events:
                other += self._events(events)
            for piece in other:
                output("stdout", piece)
            text = ""
        else:
            text = dest.take(0)
        if text:
            events, other = split_trace(text, one_firing=not self.halt_possible)
            if events:
                other += self._events(events)
            for piece in other:
                output("stdout", piece)
        warn = dest.take(1)
        if warn:
            output("stdwrn", warn)
        err = dest.take(2)
        if err:
            output("stderr", err)
            # an error of CLIPS's stops the run; a rule's own text on stderr does not
            return _capi.halt_execution(_capi.addr(self.env_ptr))
        return False

    def _live(self, index: int):
        """The held C fact of ``index`` if it is that fact and still in the list."""
        ptr = self.ptrs.get(index)
        if ptr is not None and lib.FactExistp(ptr) and lib.FactIndex(ptr) == index:
            return ptr
        return None

    def _forged(self, events: list[tuple]) -> set[int]:
        """Positions of fact events a rule printed, told by what CLIPS holds: a
        fact of a template that does not exist, a retraction of a fact that is
        still there and is not asserted again, an assertion of a fact that was
        there before with no retraction first, and a retraction and assertion
        again (a modify) of a fact whose printed old version is what the fact
        still is."""
        forged: set[int] = set()
        retracted: dict[int, int] = {}   # index -> position of its first retraction here
        for pos, ev in enumerate(events):
            kind = ev[0]
            if kind == "fire":
                continue
            index = ev[1]
            if index not in self.ptrs and not self._template_exists(ev[2]):
                # a fact CLIPS made has a template (an ordered fact's is made with it)
                forged.add(pos)
                continue
            held = index in self.ptrs and self._live(index) is not None
            if kind == "<==":
                if not held:
                    continue
                if not any(e[0] == "==>" and e[1] == index for e in events[pos + 1:]):
                    forged.add(pos)
                else:
                    retracted.setdefault(index, pos)
            elif held:
                before = retracted.get(index)
                if before is None:
                    forged.add(pos)
                elif self.parse(index, trace_tokens(events[before][2]), None) == self.read(self._live(index)):
                    forged.update((before, pos))
        return forged

    def _template_exists(self, body: str) -> bool:
        """Whether the template of a printed fact ``(name ...)`` exists in the environment."""
        name = body[1:].split(None, 1)[0].rstrip(")") if body.startswith("(") else ""
        return bool(name) and lib.FindDeftemplate(self.env_ptr, name.encode()) != ffi.NULL

    def _events(self, events: list[tuple]) -> list[str]:
        """Records from the events of a trace block; returns the texts that only
        looked like trace lines (printout of a fact that is nowhere, or of a
        change CLIPS does not hold)."""
        forged = self._forged(events)
        fake_held = [ev[0] + f" f-{ev[1]} " + ev[2] + "\n" for pos, ev in enumerate(events) if pos in forged]
        if forged:
            events = [ev for pos, ev in enumerate(events) if pos not in forged]
        last, count = _last_events(events)
        alive, wanted = self._locate(events, last)
        # An assertion of a fact that is not there and that nothing retracted
        # was printed by a rule, not by the trace.
        bogus = {i for i in wanted if count[i] == 1}
        if bogus:
            fake = [ev[0] + f" f-{ev[1]} " + ev[2] + "\n" for ev in events if ev[0] == "==>" and ev[1] in bogus]
            events = [ev for ev in events if ev[0] == "fire" or ev[1] not in bogus]
            last, _ = _last_events(events)
        else:
            fake = []
        self._record(events, last, alive)
        return fake_held + fake

    def _locate(self, events: list[tuple], last: dict[int, int]) -> tuple[dict[int, Any], set[int]]:
        """Where the facts whose last event here is an assertion are now: held
        (asserted from Python, or modified in place) or new at the end of the
        fact list, after the latest held fact still in it. Returns those found
        (index -> C fact, now held) and the indices found nowhere."""
        alive: dict[int, Any] = {}
        wanted: set[int] = set()
        for index, pos in last.items():
            if events[pos][0] == "==>":
                ptr = self._live(index)
                if ptr is not None:
                    alive[index] = ptr
                else:
                    wanted.add(index)
        if wanted:
            e = self.env_ptr
            for start in (self._tail(), ffi.NULL):
                ptr = lib.GetNextFact(e, start)
                while ptr != ffi.NULL and wanted:
                    index = lib.FactIndex(ptr)
                    if index in wanted:
                        wanted.discard(index)
                        # held as hold() would, but its dict stays known: a fact
                        # modified here was read before its firing changed it
                        lib.RetainFact(ptr)
                        old = self.ptrs.pop(index, None)
                        if old is not None:
                            lib.ReleaseFact(old)
                        self.ptrs[index] = alive[index] = ptr
                    ptr = lib.GetNextFact(e, ptr)
                if not wanted or start == ffi.NULL:
                    break
        return alive, wanted

    def _record(self, events: list[tuple], last: dict[int, int], alive: dict[int, Any]) -> None:
        """Append the firings of ``events`` to :attr:`firings` (``last``: the
        position of each fact's last event; ``alive``: facts read from CLIPS)."""
        retracted_before: dict[int, dict] = {}
        current: Firing | None = None
        for pos, ev in enumerate(events):
            kind = ev[0]
            if kind == "fire":
                matched = []
                for index in ev[2]:
                    fact = self.known.get(index)
                    if fact is None:
                        fact = self._before(index, events, pos)
                    matched.append(fact)
                current = Firing(ev[1], matched)
                self.firings.append(current)
                continue
            index, body = ev[1], ev[2]
            if kind == "<==":
                fact = self.known.pop(index, None)
                if fact is None:
                    fact = self._before(index, events, pos)
                retracted_before[index] = fact
                if current is not None:
                    current.retracted.append(fact)
                if last[index] == pos:          # gone for good
                    self.forget(index)
                continue
            # "==>": read from CLIPS when this is the version still there
            ptr = alive.get(index) if last[index] == pos else None
            if ptr is not None:
                fact = self.read(ptr)
            else:
                toks = trace_tokens(body)
                base = retracted_before.get(index) if "..." in toks else None
                fact = self.parse(index, toks, base)
            self.known[index] = fact
            if current is not None:
                current.asserted.append(fact)

    def _before(self, index: int, events: list[tuple], pos: int) -> dict:
        """Fact ``index`` as it was at event ``pos``: from CLIPS when no later
        event of this block changes it, else from its next printed retraction."""
        changed_later = any(ev[0] == "==>" and ev[1] == index for ev in events[pos:])
        if not changed_later:
            return self.lookup(index)
        for ev in events[pos:]:
            if ev[0] == "<==" and ev[1] == index:
                fact = self.parse(index, trace_tokens(ev[2]), None)
                self.known[index] = fact
                return fact
        return self.lookup(index)


def _last_events(events: list[tuple]) -> tuple[dict[int, int], dict[int, int]]:
    """Per fact index: the position of its last event in ``events``, and its
    number of events (FIRE lines left out)."""
    last: dict[int, int] = {}
    count: dict[int, int] = {}
    for pos, ev in enumerate(events):
        if ev[0] != "fire":
            last[ev[1]] = pos
            count[ev[1]] = count.get(ev[1], 0) + 1
    return last, count


def record_run(env, rec: Recorder, limit: int | None, output: Callable[[str, str], None],
               stop: Callable[[], bool]) -> int:
    """:meth:`Recorder.run` with ``(watch facts)`` on for the run's length
    (turned on and off through a function call builder: the same command
    without parsing text, 2 us instead of ~60 us, twice per run)."""
    e = env._env
    _capi.call_function(e, b"watch", b"facts")
    try:
        return rec.run(env, limit, output, stop)
    finally:
        # a function call clears the halt flag that tells CLIPS's own errors apart
        stopped = _capi.halt_execution(_capi.addr(e))
        _capi.call_function(e, b"unwatch", b"facts")
        if stopped:
            _capi.set_halt_execution(_capi.addr(e), True)
