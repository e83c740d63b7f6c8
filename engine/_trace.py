"""Firing records from CLIPS's own watch trace, captured at C speed.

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

import ctypes
import re
from dataclasses import dataclass, field
from typing import Any, Callable

import clips
import clips._clips
from clips._clips import ffi, lib

# ---------------------------------------------------------------------------
# C entry points clipspy does not wrap

_SO = ctypes.CDLL(clips._clips.__file__)
try:
    _open_sb = _SO.OpenStringBuilderDestination
    _close_sb = _SO.CloseStringBuilderDestination
except AttributeError:  # a clipspy build that does not export them
    _open_sb = _close_sb = None
else:
    _open_sb.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p]
    _open_sb.restype = ctypes.c_bool
    _close_sb.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    _close_sb.restype = ctypes.c_bool

AVAILABLE = _open_sb is not None

# CLIPS calls the functions added with AddAfterRuleFiresFunction right after each
# firing, inside Run, before it looks at the halt flag: the one exact place to
# cut a whole run's trace into firings (and to learn which rule fired).
_FIRED = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p)
try:
    _add_after = _SO.AddAfterRuleFiresFunction
    _remove_after = _SO.RemoveAfterRuleFiresFunction
except AttributeError:  # pragma: no cover - every clipspy 1.0.6 build has them
    _add_after = _remove_after = None
else:
    _add_after.argtypes = [ctypes.c_void_p, ctypes.c_char_p, _FIRED, ctypes.c_int, ctypes.c_void_p]
    _add_after.restype = ctypes.c_bool
    _remove_after.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    _remove_after.restype = ctypes.c_bool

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


def _addr(ptr) -> int:
    return int(ffi.cast("uintptr_t", ptr))


def find_fact(env_ptr, index: int):
    """The C fact of index ``index`` in the environment's fact list, or None."""
    ptr = lib.GetNextFact(env_ptr, ffi.NULL)
    while ptr != ffi.NULL:
        if lib.FactIndex(ptr) == index:
            return ptr
        ptr = lib.GetNextFact(env_ptr, ptr)
    return None


class Destinations:
    """``stdout``/``stdwrn``/``stderr`` of one environment written into C string
    builders for as long as the ``with`` block lasts; the Python routers are off."""

    def __init__(self, env_ptr, size: int):
        self.env_ptr = env_ptr
        self.addr = _addr(env_ptr)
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
                if not _open_sb(self.addr, name, _addr(sb)):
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
            _close_sb(self.addr, name)
        for sb in self.builders:
            lib.SBDispose(sb)
        self.builders = []
        for name in ROUTERS:
            lib.ActivateRouter(e, name)


# ---------------------------------------------------------------------------
# The printed trace

_FIRE_RE = re.compile(r"FIRE\s+\d+\s+(\S+):(?:\s+(.*))?$")
_MARK_RE = re.compile(r"(==>|<==) f-(\d+)\s+(.*)", re.S)
_LINE_START = re.compile(r"FIRE\s+\d+ \S+:(?: |$)|==> f-\d+ |<== f-\d+ ")
_NUMBER_RE = re.compile(r"[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)$")
_SPECIAL_FLOATS = {"inf.0": float("inf"), "-inf.0": float("-inf"), "+inf.0": float("inf")}


def atom_value(token: str) -> Any:
    """A trace token as Python (a string token keeps its leading quote mark)."""
    if token.startswith('"'):
        return token[1:]
    if token in _SPECIAL_FLOATS:
        return _SPECIAL_FLOATS[token]
    if _NUMBER_RE.match(token):
        try:
            return int(token)
        except ValueError:
            return float(token)
    return token


def trace_tokens(text: str) -> list[str]:
    """Tokens of a fact as the trace prints it: parentheses, atoms, and strings
    (marked by a leading quote) that end at a quote followed by a space, a
    parenthesis or the end of the text."""
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
        elif c in "()":
            out.append(c)
            i += 1
        elif c == '"':
            j = i + 1
            while j < n and not (text[j] == '"' and (j + 1 == n or text[j + 1].isspace() or text[j + 1] in "()")):
                j += 1
            out.append('"' + text[i + 1:j])
            i = j + 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in "()":
                j += 1
            out.append(text[i:j])
            i = j
    return out


def split_trace(text: str, one_firing: bool = False) -> tuple[list[tuple], list[str]]:
    """The trace lines of ``text`` as events, and the other text (printout) as
    pieces in order. Events: ``("fire", rule, [indices])`` and
    ``("==>"|"<==", index, fact_text)``. With ``one_firing`` the text is what
    one firing printed: only its first line can be a FIRE line."""
    events: list[tuple] = []
    other: list[str] = []
    lines = text.split("\n")
    last = len(lines) - 1
    k = 0
    while k <= last:
        line = lines[k]
        start = _LINE_START.search(line)
        if start and one_firing and k and line[start.start()] == "F":
            start = None
        if start:
            if start.start():
                # printout text without a newline before the trace line
                other.append(line[:start.start()])
                line = line[start.start():]
            if line[0] == "F":
                m = _FIRE_RE.match(line)
                basis = [int(item[2:]) for item in (m.group(2) or "").split(",") if item.startswith("f-")]
                events.append(("fire", m.group(1), basis))
            else:
                m = _MARK_RE.match(line)
                body = m.group(3)
                # A printed fact ends with its closing parenthesis: a line that
                # does not is cut by a newline inside a string slot.
                while not body.endswith(")") and k < last:
                    k += 1
                    body += "\n" + lines[k]
                events.append((m.group(1), int(m.group(2)), body))
        else:
            other.append(line if k == last else line + "\n")
        k += 1
    return events, [piece for piece in other if piece]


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
                hook = _FIRED(lambda _env, _act, _ctx: pieces.append(dest.take(0)))
                added = _add_after is not None and _add_after(_addr(e), b"cellsup-trace", hook, 0, None)
                try:
                    fired = lib.Run(e, -1 if limit is None else limit)
                finally:
                    if added:
                        _remove_after(_addr(e), b"cellsup-trace")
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
        CLIPS wrote to stderr (an error: the run stops there). ``pieces``: a whole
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
            return True
        return False

    def _live(self, index: int):
        """The held C fact of ``index`` if it is that fact and still in the list."""
        ptr = self.ptrs.get(index)
        if ptr is not None and lib.FactExistp(ptr) and lib.FactIndex(ptr) == index:
            return ptr
        return None

    def _events(self, events: list[tuple]) -> list[str]:
        """Records from the events of a trace block; returns the texts that only
        looked like trace lines (printout of a fact that is nowhere)."""
        last: dict[int, int] = {}
        count: dict[int, int] = {}
        for pos, ev in enumerate(events):
            if ev[0] != "fire":
                last[ev[1]] = pos
                count[ev[1]] = count.get(ev[1], 0) + 1
        # Where the facts whose last event here is an assertion are now: held
        # (asserted from Python, or modified in place) or new at the end of the
        # fact list, after the latest held fact still in it.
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
        # An assertion of a fact that is not there and that nothing retracted
        # was printed by a rule, not by the trace.
        bogus = {i for i in wanted if count[i] == 1}
        if bogus:
            fake = [ev[0] + f" f-{ev[1]} " + ev[2] + "\n" for ev in events if ev[0] == "==>" and ev[1] in bogus]
            events = [ev for ev in events if ev[0] == "fire" or ev[1] not in bogus]
            last = {}
            for pos, ev in enumerate(events):
                if ev[0] != "fire":
                    last[ev[1]] = pos
        else:
            fake = []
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
        return fake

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
