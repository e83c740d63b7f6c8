"""The CLIPS engine: one :class:`Engine` over a ``clips.Environment``.

The engine holds the knowledge base as CLIPS constructs (the deftemplates, the
hand-written rules of ``kb/rules/*.clp`` and the learned rules of
``kb/learned/*.clp``) and as facts (every taxonomy node, its classification
attributes and every causal link), so that rules can reason over the model of
errors. Python and rules exchange the facts of ``docs/interfaces.md``
("CLIPS fact templates").

What the engine guarantees:

* **Atomic loads.** Every load or reload builds a fresh environment, loads
  everything into it and swaps it in only when all of it loaded. A failed
  reload raises :class:`~engine.errors.ClipsError` (one diagnostic per CLIPS
  message, with the file and line CLIPS gives) and the previous KB and its
  facts keep running. On a successful reload the world-model facts (every fact
  not derived from the KB) are re-asserted into the new environment.
* **Safe loading by default.** Before CLIPS sees a file, ``kb.clp.check_clp``
  rejects every call of a function outside the safe allowlist, the engine's
  registered Python functions and the KB's own deffunctions. ``trust=True``
  skips the check for files the user vouches for.
* **No silent callback failures.** A Python exception inside a function called
  from a rule makes :meth:`Engine.run` raise :class:`~engine.errors.CallbackError`
  with the original exception as ``__cause__``; a CLIPS run-time error in a
  rule action raises :class:`~engine.errors.EngineError`.
* **Output capture.** ``printout`` and CLIPS error messages go to the
  ``engine.clips`` logger and to a buffer (:meth:`Engine.take_output`), never to
  the process's stdout.
* **Firing records.** With ``record=True`` every rule firing is kept as a
  :class:`Firing`: the rule, the facts that matched it and the facts its actions
  asserted and retracted. The engine turns on CLIPS's own ``(watch rules)`` and
  ``(watch facts)`` trace (the only place CLIPS 6.4 reports an activation's
  basis at firing time), has CLIPS write it into C string buffers, and reads
  the facts themselves from CLIPS after each firing (see ``engine/_trace.py``).
  With ``record=False`` the trace is off and recording costs nothing.

Example:

>>> eng = Engine(record=True)
>>> eng.build('(deftemplate sensor (slot name) (slot value))')
>>> eng.build('(defrule low (sensor (name ?n) (value 0)) => (assert (alarm ?n)))')
>>> eng.assert_fact("sensor", name="feeder-stock", value=0)
1
>>> eng.run()
1
>>> eng.firings[0].rule, eng.firings[0].matched[0]["name"]
('low', 'feeder-stock')
>>> [f["implied"] for f in eng.facts("alarm")]
[['feeder-stock']]
"""
from __future__ import annotations

import dataclasses
import logging
import re
import tempfile
from collections import deque
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import clips
from clips._clips import ffi, lib
from clips.common import environment_builder

from kb.errors import Diagnostic

from . import _trace, sandbox as _sandbox
from ._trace import Firing, atom_value as _atom_value
from .errors import BudgetError, CallbackError, ClipsError, EngineError

__all__ = ["Engine", "Firing", "KB_TEMPLATES", "builtin_rule_files", "clips_diagnostics"]

log = logging.getLogger(__name__)
clips_log = logging.getLogger("engine.clips")

# Templates whose facts the engine derives from the KB object; everything else
# is world-model state that survives a reload.
KB_TEMPLATES = frozenset({"taxonomy-node", "taxonomy-attribute", "causal-link", "initial-fact"})

# CLIPS message ids -> our stable codes.
_CODE_OF = {
    "PRNTUTIL2": "KB301",   # syntax error
    "TMPLTDEF1": "KB303",   # invalid slot for the template
    "EXPRNPSR3": "KB304",   # missing function declaration
    "CSTRCPSR4": "KB305",   # cannot redefine while in use
    "CSTRNCHK1": "KB306",   # constraint violation (type / allowed values)
    "RULECSTR3": "KB306",
    "FACTRHS1": "KB302",    # template does not exist (RHS)
}
_MESSAGE_RE = re.compile(r"\[([A-Z]+\d+)\] (?:(.+?), Line (\d+): )?(.*)")
_SYMBOL_RE = re.compile(r'[^\s()&|<~;"?$]\S*')
_BAD_IN_SYMBOL = re.compile(r'[\s()&|~;"]')
_NUMBER_RE = re.compile(r"[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)$")
_RESTARTS_FACTS = re.compile(r"\(\s*(?:clear|reset)[\s)]")
_KEEP = object()


# ---------------------------------------------------------------------------
# Value conversion


def _is_symbol_text(text: str) -> bool:
    """True when ``text`` can be written as a bare CLIPS symbol."""
    return bool(text) and not _BAD_IN_SYMBOL.search(text) and text[0] not in "?$<" \
        and not _NUMBER_RE.match(text)


def to_python(value: Any) -> Any:
    """A clipspy value as plain Python: symbols and strings -> str, multifields -> list.

    A fact becomes its index and its clipspy wrapper is released (see :func:`_unpin`).
    """
    if isinstance(value, str):
        return str(value)
    if isinstance(value, tuple):
        return [to_python(v) for v in value]
    if isinstance(value, (clips.facts.Fact,)):
        index = value.index
        _unpin(value)
        return index
    return value


def _unpin(fact) -> None:
    """Give back, now, the hold a clipspy ``Fact`` wrapper has on its CLIPS fact.

    A wrapper calls ``RetainFact`` when made, but clipspy 1.0.6's ``Fact.__del__``
    calls the one-argument ``ReleaseFact`` with two arguments and swallows the
    TypeError: the fact stays busy for the environment's life. CLIPS then never
    frees it once retracted, and ``DestroyEnvironment`` cannot free the
    multifields of such facts ("[ENVRNMNT8] Environment data not fully
    deallocated"). Removing ``_fact`` makes the wrapper's own ``__del__`` a no-op,
    so this stays right should clipspy fix its release.
    """
    ptr = fact._fact
    del fact._fact
    lib.ReleaseFact(ptr)


# Slot modes: how a Python str is written into a slot.
_SYM, _STR, _AUTO = 0, 1, 2


def _slot_mode(types: tuple) -> int:
    has_sym, has_str = "SYMBOL" in types, "STRING" in types
    if has_sym and not has_str:
        return _SYM
    if has_str and not has_sym:
        return _STR
    return _AUTO


class _Writer:
    """Writes Python values into CLIPSValue structs of one environment."""

    __slots__ = ("env", "ptr", "val", "item")

    def __init__(self, env: clips.Environment):
        self.env = env
        self.ptr = env._env
        self.val = ffi.new("CLIPSValue *")
        self.item = ffi.new("CLIPSValue *")

    def atom(self, value: Any, mode: int):
        ptr = self.ptr
        if isinstance(value, str):
            if isinstance(value, clips.Symbol):
                return lib.CreateSymbol(ptr, value.encode())
            if mode == _SYM or (mode == _AUTO and _is_symbol_text(value)):
                return lib.CreateSymbol(ptr, value.encode())
            return lib.CreateString(ptr, value.encode())
        if isinstance(value, bool):
            return lib.CreateBoolean(ptr, value)
        if isinstance(value, int):
            return lib.CreateInteger(ptr, value)
        if isinstance(value, float):
            return lib.CreateFloat(ptr, value)
        if value is None:
            return lib.CreateSymbol(ptr, b"nil")
        raise TypeError(f"cannot write {type(value).__name__} {value!r} into a CLIPS slot")

    def value(self, value: Any, mode: int):
        """Fill ``self.val`` with ``value`` (a list/tuple becomes a multifield)."""
        if isinstance(value, (list, tuple)):
            if not value:
                self.val.value = lib.EmptyMultifield(self.ptr)
                return self.val
            mb = environment_builder(self.ptr, "multifield")
            lib.MBReset(mb)
            for item in value:
                self.item.value = self.atom(item, mode)
                lib.MBAppend(mb, self.item)
            self.val.value = lib.MBCreate(mb)
        else:
            self.val.value = self.atom(value, mode)
        return self.val


def format_value(value: Any) -> str:
    """A Python value as CLIPS source text (strings quoted, lists space-joined)."""
    if isinstance(value, (list, tuple)):
        return " ".join(format_value(v) for v in value)
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, (int, float)):
        return repr(value)
    if value is None:
        return "nil"
    text = str(value)
    if isinstance(value, clips.Symbol) or _is_symbol_text(text):
        return text
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


# ---------------------------------------------------------------------------
# Reading CLIPS messages and the watch trace


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def escape_controls(text: str) -> str:
    """``text`` with its control characters (but line feeds and tabs) written as
    ``\\xNN`` escapes, so that rule output cannot drive the terminal.

    >>> escape_controls("red\x1b[2Jalert\n")
    'red\\x1b[2Jalert\n'
    """
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", text)


def clips_diagnostics(text: str, default_path: str = "<clips>") -> list[Diagnostic]:
    """Turn CLIPS error output into diagnostics ``path:line: [KB3xx] message``.

    >>> d = clips_diagnostics("[TMPLTDEF1] r.clp, Line 4: Invalid slot 'y' not defined.\\n")
    >>> str(d[0])
    "r.clp:4: [KB303] Invalid slot 'y' not defined. (CLIPS TMPLTDEF1)"
    """
    diags: list[Diagnostic] = []
    lines = text.splitlines()
    for i, raw in enumerate(lines):
        m = _MESSAGE_RE.search(raw)
        if not m or not raw.lstrip().startswith("["):
            continue
        clips_id, path, line, message = m.groups()
        message = message.strip()
        # The rest of the message runs to the blank line; the echo follows "ERROR:".
        j = i + 1
        while j < len(lines) and lines[j].strip() and not lines[j].startswith("ERROR:"):
            message += " " + lines[j].strip()
            j += 1
        echo = []
        while j < len(lines) and not lines[j].strip():
            j += 1
        if j < len(lines) and lines[j].startswith("ERROR:"):
            k = j + 1
            while k < len(lines) and lines[k].strip() and not lines[k].lstrip().startswith("["):
                echo.append(lines[k].strip())
                k += 1
        code = _CODE_OF.get(clips_id, "KB300")
        if clips_id == "PRNTUTIL2" and echo:
            # CLIPS calls a pattern on a template it does not know a syntax error;
            # the echo ends at the offending "(name (" so the name can be given.
            tail = re.search(r"\((\S+) \($", " ".join(echo))
            if tail and not tail.group(1).startswith(("defrule", "deftemplate", "deffacts")):
                code = "KB302"
                message = f"pattern on undefined template '{tail.group(1)}' ({message})"
        diags.append(Diagnostic(path or default_path, int(line) if line else None, code,
                                f"{message} (CLIPS {clips_id})"))
    return diags


class _Capture(clips.Router):
    """Router for one environment: output into a buffer and logging. (During a
    recorded run CLIPS writes into C buffers instead, handed here afterwards.)"""

    NAMES = frozenset({"stdout", "stdwrn"})

    def __init__(self):
        # Above clipspy's error router (40); stderr is left to that router,
        # which passes it on to _ErrorCapture below it.
        super().__init__("cellsup-capture", 50)
        self.partial: dict[str, str] = {}
        self.lines: deque[str] = deque(maxlen=2000)
        self.errors: list[str] = []          # stderr text since the last mark
        self.quiet = False

    def query(self, name: str) -> bool:
        return name in self.NAMES

    def write(self, name: str, message: str) -> None:
        if name == "stderr":
            self.errors.append(message)
        text = self.partial.get(name, "") + message
        *done, rest = text.split("\n")
        self.partial[name] = rest
        for line in done:
            self.lines.append(line)
            if not self.quiet:
                # stderr text becomes an exception or a diagnostic; log it quietly.
                level = {"stdout": logging.INFO, "stdwrn": logging.WARNING}.get(name, logging.DEBUG)
                if clips_log.isEnabledFor(level):
                    clips_log.log(level, "%s", escape_controls(line))

    def take(self) -> str:
        text = "\n".join(self.lines)
        if self.lines:
            text += "\n"
        self.lines.clear()
        for name in list(self.partial):
            text += self.partial.pop(name)
        return text


_T = clips.common.CLIPSType
_LEXEME_TYPES = frozenset({int(_T.SYMBOL), int(_T.STRING), int(_T.INSTANCE_NAME)})
_FLOAT_TYPE, _INTEGER_TYPE = int(_T.FLOAT), int(_T.INTEGER)
_MULTIFIELD_TYPE, _FACT_ADDRESS_TYPE = int(_T.MULTIFIELD), int(_T.FACT_ADDRESS)


def _plain(env_ptr, v) -> Any:
    """A CLIPSValue as plain Python, read straight from the C struct (what
    ``to_python(clips.values.python_value(...))`` gives, without the objects)."""
    t = v.header.type
    if t in _LEXEME_TYPES:
        return ffi.string(v.lexemeValue.contents).decode()
    if t == _INTEGER_TYPE:
        return v.integerValue.contents
    if t == _FLOAT_TYPE:
        return v.floatValue.contents
    if t == _MULTIFIELD_TYPE:
        mf = v.multifieldValue
        return [_plain(env_ptr, mf.contents + i) for i in range(mf.length)]
    if t == _FACT_ADDRESS_TYPE:
        return lib.FactIndex(v.factValue)
    return to_python(clips.values.python_value(env_ptr, v))


def _template_slots(cache: dict, tpl_ptr) -> tuple[str, list[tuple[str, bytes]] | None]:
    """Name and slot names of a deftemplate, from ``cache`` (keyed by its C
    pointer; the engine empties it whenever constructs may have changed, since
    a freed template's address may be reused)."""
    key = int(ffi.cast("uintptr_t", tpl_ptr))
    got = cache.get(key)
    if got is None:
        name = ffi.string(lib.DeftemplateName(tpl_ptr)).decode()
        if lib.ImpliedDeftemplate(tpl_ptr):
            slots = None
        else:
            v = ffi.new("CLIPSValue *")
            lib.DeftemplateSlotNames(tpl_ptr, v)
            mf = v.multifieldValue
            names = [ffi.string((mf.contents + i).lexemeValue.contents).decode() for i in range(mf.length)]
            slots = [(n, n.encode()) for n in names]
        got = cache[key] = (name, slots)
    return got


def _fact_dict_ptr(env_ptr, ptr, cache: dict, value=None) -> dict:
    """The fact at C pointer ``ptr`` as ``{"__template", "__index", **slots}``."""
    name, slots = _template_slots(cache, lib.FactDeftemplate(ptr))
    d = {"__template": name, "__index": lib.FactIndex(ptr)}
    v = value if value is not None else ffi.new("CLIPSValue *")
    if slots is None:
        lib.GetFactSlot(ptr, ffi.NULL, v)
        d["implied"] = _plain(env_ptr, v)
    else:
        for slot, key in slots:
            lib.GetFactSlot(ptr, key, v)
            d[slot] = _plain(env_ptr, v)
    return d


class _Input(clips.Router):
    """The terminal's input (``stdin``) for ``read``/``readline`` in rules: the
    engine's :attr:`Engine.input` stream, at end of input when there is none,
    so that a rule never blocks on the process's own stdin."""

    def __init__(self, box: list):
        super().__init__("cellsup-input", 20)
        self.box = box            # [stream or None], shared with the engine across reloads
        self.back: list[int] = []

    def query(self, name: str) -> bool:
        return name == "stdin"

    def read(self, name: str) -> int:
        if self.back:
            return self.back.pop()
        stream = self.box[0]
        if stream is None:
            return -1
        ch = stream.read(1)
        if not ch:
            return -1
        data = ch.encode() if isinstance(ch, str) else ch
        if len(data) > 1:  # a multi-byte character: CLIPS reads bytes
            self.back.extend(reversed(data[1:]))
        return data[0]

    def unread(self, name: str, char: int) -> int:
        self.back.append(char)
        return 1


class _ErrorCapture(clips.Router):
    """Receives stderr from clipspy's error router and hands it to :class:`_Capture`."""

    def __init__(self, capture: _Capture):
        super().__init__("cellsup-errors", 30)
        self.capture = capture

    def query(self, name: str) -> bool:
        return name == "stderr"

    def write(self, name: str, message: str) -> None:
        self.capture.write(name, message)


# ---------------------------------------------------------------------------


class Engine:
    """A CLIPS engine holding a knowledge base; see the module docstring.

    Parameters
    ----------
    kb : KnowledgeBase, optional
        Loaded at once with :meth:`load_kb`.
    trust : bool
        Skip the static safety check of ``.clp`` text (default: check).
    record : bool
        Record every rule firing in :attr:`firings`.
    """

    def __init__(self, kb=None, *, trust: bool = False, record: bool = True,
                 load_budget: "_sandbox.LoadBudget | None" = _sandbox.LoadBudget(),
                 max_firings: int | None = 100_000):
        self.trust = trust
        #: budget of an unchecked load's trial in a child process (None: no trial)
        self.load_budget = load_budget
        #: rule firings one :meth:`run` may take before it is stopped (None: no limit)
        self.max_firings = max_firings
        self.firings: list[Firing] = []
        self._record = record
        self._functions: dict[str, Callable] = {}
        self._callback_errors: list[tuple[str, BaseException]] = []
        self._files: list[Path] = []
        #: rule names per loaded .clp file, in load order
        self.rules_by_file: dict[str, list[str]] = {}
        self._loaded_rules_by_file: dict[str, list[str]] = {}
        self._kb = None
        self._recorder: _trace.Recorder | None = None
        self._may_halt = False     # a loaded construct can call (halt)
        self._capture: _Capture
        self._input: list = [None]
        self._env = self._fresh_env()
        self._install(self._env)
        if kb is not None:
            self.load_kb(kb)

    # -- environment lifecycle ---------------------------------------------------

    def _fresh_env(self) -> clips.Environment:
        env = clips.Environment()
        cap = _Capture()
        env.add_router(cap)
        env.add_router(_ErrorCapture(cap))
        env.add_router(_Input(self._input))
        return env

    @property
    def input(self):
        """The text stream ``read``/``readline`` of the rules read the terminal
        from (None, the default: end of input at once)."""
        return self._input[0]

    @input.setter
    def input(self, stream) -> None:
        self._input[0] = stream

    def _install(self, env: clips.Environment) -> None:
        """Make ``env`` the engine's environment (router, recorder, caches)."""
        self._env = env
        self._capture = next(r for r in env.routers() if isinstance(r, _Capture))
        self._slot_modes: dict[str, dict[str, int]] = {}
        self._tpl_slots: dict = {}
        self._multi_cache: dict[str, frozenset[str]] = {}
        self._writer = _Writer(env)
        if self._recorder is not None:
            self._recorder.close()
        self._recorder = self._new_recorder() if self._record else None
        self._set_watch(env, self._record)

    def _new_recorder(self) -> "_trace.Recorder":
        if not _trace.AVAILABLE:
            raise EngineError("this clipspy build does not export CLIPS's string-builder "
                              "router functions; firing records need them (use record=False)")
        e, cache = self._env._env, self._tpl_slots
        rec = _trace.Recorder(e, lambda ptr: _fact_dict_ptr(e, ptr, cache), self._parse_fact, self.firings)
        rec.halt_possible = self._may_halt
        return rec

    def _fresh_recorder(self) -> None:
        """A new recorder that holds every fact now in the environment."""
        self._recorder = self._new_recorder()
        self._replay_known()

    def _note_constructs(self, text: str) -> None:
        """Remember when CLIPS text entering the engine can call ``(halt)``."""
        if not self._may_halt and _trace.calls_halt(text):
            self._may_halt = True
            if self._recorder is not None:
                self._recorder.halt_possible = True

    @staticmethod
    def _flush_garbage(env: clips.Environment) -> None:
        """Let CLIPS free the facts retracted while something held them.

        A fact retracted while held (``RetainFact``) is kept as garbage after
        it is released, until a later top-level call runs CLIPS's garbage
        collection; ``DestroyEnvironment`` frees such facts but not their
        multislot values. clipspy exposes no call for the collection itself, so a
        side-effect-free function call stands in for it (~1 us, no parsing).
        """
        fcb = lib.CreateFunctionCallBuilder(env._env, 0)
        try:
            lib.FCBCall(fcb, b"time", ffi.new("CLIPSValue *"))
        finally:
            lib.FCBDispose(fcb)

    def _retire(self, env: clips.Environment) -> None:
        """Everything to do before ``env`` (no longer the engine's) is destroyed:
        the engine's holds on its facts were given back by :meth:`_install`."""
        self._flush_garbage(env)

    @staticmethod
    def _set_watch(env: clips.Environment, on: bool) -> None:
        # (watch facts) is turned on by run() only, for the facts rules assert.
        env.eval("(watch rules)" if on else "(unwatch rules)")
        env.eval("(unwatch facts)")

    @property
    def env(self) -> clips.Environment:
        """The raw ``clips.Environment`` (for the shell and benches)."""
        # whoever holds the raw environment may change its templates, or build
        # a rule that halts
        self._forget_templates()
        self._note_constructs("(halt)")
        return self._env

    @property
    def record(self) -> bool:
        return self._record

    @record.setter
    def record(self, on: bool) -> None:
        on = bool(on)
        if on and not self._record:
            # Facts asserted while recording was off are read once so that
            # firings on them can still show their slots.
            self._record = True
            self._fresh_recorder()
        elif not on:
            self._record = False
            if self._recorder is not None:
                self._recorder.close()
            self._recorder = None
        self._set_watch(self._env, on)

    @property
    def files(self) -> list[Path]:
        """The .clp files loaded, in load order."""
        return list(self._files)

    @property
    def kb(self):
        return self._kb

    # -- loading -------------------------------------------------------------------

    def load_kb(self, kb, *, trust: bool | None = None) -> None:
        """Load a :class:`kb.KnowledgeBase`: its rule and learned files, then its
        taxonomy nodes and causal links as facts. Atomic."""
        rule_files = list(kb.rule_files)
        if not rule_files:
            # A KB folder of YAML only still needs the templates that hold its facts.
            rule_files = builtin_rule_files()
        files = [Path(p) for p in rule_files + list(kb.learned_files)]
        self._rebuild(files, kb, trust=trust, carry=False)

    def load_rules(self, paths: Iterable[str | Path], trust: bool | None = None) -> None:
        """Add .clp files to what is loaded (a file already loaded is re-read). Atomic."""
        new = [Path(p) for p in paths]
        files = [f for f in self._files if f not in new] + new
        self._rebuild(files, self._kb, trust=trust, carry=True)

    def reload_rules(self, paths: Iterable[str | Path] | None = None,
                     trust: bool | None = None, *, kb=_KEEP) -> None:
        """Re-read the loaded .clp files from disk (or load exactly ``paths``
        instead). Atomic; world-model facts carry over. ``kb``: the knowledge
        base whose facts go in with the rules (default: the one held)."""
        files = list(self._files) if paths is None else [Path(p) for p in paths]
        self._rebuild(files, self._kb if kb is _KEEP else kb, trust=trust, carry=True)

    def check_files(self, paths: Sequence[str | Path], trust: bool | None = None) -> list[Diagnostic]:
        """Diagnostics for ``paths`` loaded together into a throwaway environment
        (safety check, then CLIPS's own load errors). Nothing changes in this engine."""
        try:
            self._build_env([Path(p) for p in paths], None, trust=trust)
        except ClipsError as exc:
            return list(exc.diagnostics)
        return []

    def _rebuild(self, files: list[Path], kb, *, trust: bool | None, carry: bool) -> None:
        carried = self._world_facts() if carry else []
        # the guardian learns the new files before CLIPS sees them, and times the load
        _sandbox.note_files(files)
        _sandbox.load_started()
        try:
            env = self._build_env(files, kb, trust=trust, carried=carried)
        except BaseException:
            _sandbox.note_files(self._files)  # the previous rules stay in use
            raise
        finally:
            _sandbox.load_ended()
        old = self._env
        self._may_halt = self._built_may_halt
        self._install(env)
        self._files = files
        self._kb = kb
        self.rules_by_file = self._loaded_rules_by_file
        self._replay_known()
        self._retire(old)
        del old
        # a count, not facts(): that reads every slot of every fact
        log.info("loaded %d .clp files, %d facts", len(files), sum(1 for _ in self._fact_ptrs()))

    def _build_env(self, files: list[Path], kb, *, trust: bool | None,
                   carried: Sequence[dict] = ()) -> clips.Environment:
        trust = self.trust if trust is None else trust
        texts: list[tuple[Path, str]] = []
        diags: list[Diagnostic] = []
        from kb.errors import KBError
        from kb.loader import kb_folder_of, read_clp_text

        for path in files:
            # read once: what is checked below is what CLIPS gets
            try:
                texts.append((path, read_clp_text(path, kb_folder_of(path))))
            except KBError as exc:
                diags.extend(exc.diagnostics)
        if diags:
            raise ClipsError(diagnostics=diags)
        if not trust:
            diags = self._safety_diagnostics(texts)
            if diags:
                raise ClipsError(diagnostics=diags)
            if self.load_budget is not None:
                # what passed the check may still crash, hang or exhaust CLIPS:
                # try it in a disposable child first
                populate = None
                if kb is not None or carried:
                    def populate(env):  # the engine's own facts, as below
                        if kb is not None:
                            self._assert_kb_facts(env, kb)
                        if carried:
                            self._assert_carried(env, carried)
                fault = _sandbox.probe_load([(str(p), [c for _, c in _construct_pieces(t)]) for p, t in texts],
                                            functions=tuple(self._functions),
                                            seconds=self.load_budget.seconds,
                                            memory_mib=self.load_budget.memory_mib, populate=populate)
                if fault is not None:
                    raise ClipsError(diagnostics=[fault])
        env = self._fresh_env()
        cap = next(r for r in env.routers() if isinstance(r, _Capture))
        cap.quiet = True
        for name, fn in self._functions.items():
            env.define_function(self._wrap(name, fn), name)
        by_file: dict[str, list[str]] = {}
        seen: set[str] = set()
        # CLIPS loads the very text that was checked, from a private copy: the
        # file itself may change between the check and the load. Its messages
        # name the copy; they are given the file's own path back. Checked text
        # goes in one construct at a time, each alone in its copy (CLIPS's line
        # numbers in it are moved by the line it starts on in the file, back to
        # the file's own): should CLIPS refuse a construct, its error recovery, which
        # scans on for the next construct keyword, finds nothing more to read.
        with tempfile.TemporaryDirectory(prefix="cellsup-load-") as tmp:
            number = 0
            for path, text in texts:
                pieces = [(1, text)] if trust else _construct_pieces(text)
                for first, piece in pieces:
                    number += 1  # a new file each time: truncating one is slow on some file systems
                    copy = Path(tmp) / f"{number}.clp"
                    copy.write_text(piece, encoding="utf-8")
                    cap.errors.clear()
                    try:
                        env.load(str(copy))
                    except clips.CLIPSError as exc:
                        said = "".join(cap.errors).replace(str(copy), str(path))
                        found = [d if d.line is None else dataclasses.replace(d, line=d.line + first - 1)
                                 for d in clips_diagnostics(said, str(path))] or [
                            Diagnostic(str(path), None, "KB300",
                                       str(exc).replace(str(copy), str(path)) or "CLIPS could not load the file")]
                        diags.extend(found)
                names = [r.name for r in env.rules()]
                by_file[str(path)] = [n for n in names if n not in seen]
                seen.update(names)
        if diags:
            raise ClipsError(diagnostics=diags)
        cap.errors.clear()
        try:
            env.reset()
        except clips.CLIPSError as exc:
            raise ClipsError(f"reset failed: {''.join(cap.errors) or exc}",
                             path=str(files[0]) if files else "<kb>", code="KB300") from exc
        if kb is not None:
            self._assert_kb_facts(env, kb)
        if carried:
            self._assert_carried(env, carried)
        cap.quiet = False
        cap.errors.clear()
        self._loaded_rules_by_file = by_file
        self._built_may_halt = any(_trace.calls_halt(text) for _, text in texts)
        return env

    def _safety_diagnostics(self, texts: list[tuple[Path, str]]) -> list[Diagnostic]:
        from kb.clp import (ClpSyntaxError, call_graph, check_clp, read_forms,  # kb's static checker
                            recursion_diagnostics, scan_definitions)

        # Deffunctions and templates of any file of the set count for all of them.
        own: set[str] = set()
        templates: dict[str, set[str]] = {}
        for _, text in texts:
            defs = scan_definitions(text)
            own |= set(defs.functions)
            for name, slots in defs.templates.items():
                templates.setdefault(name, set()).update(slots)
        allowed = frozenset(self._functions)
        diags: list[Diagnostic] = []
        graphs = []
        for path, text in texts:
            diags.extend(check_clp(text, str(path), allowed=allowed, deffunctions=frozenset(own),
                                   templates=templates))
            try:
                graphs.append((str(path), call_graph(read_forms(text))))
            except ClpSyntaxError:
                pass  # reported above
        # recursion through functions of several files
        seen = {(d.path, d.line, d.code) for d in diags}
        diags.extend(d for d in recursion_diagnostics(graphs) if (d.path, d.line, d.code) not in seen)
        return diags

    def check_text(self, text: str, path: str = "<input>", *, extra: Iterable[str] = ()) -> list[Diagnostic]:
        """The safety check for text typed at the shell (``extra`` names more allowed functions)."""
        from kb.clp import check_clp

        own = {f.name for f in self._env.functions()} | {g.name for g in self._env.generics()}
        templates = {t.name: {sl.name for sl in t.slots} for t in self._env.templates() if not t.implied}
        # the loaded templates exist before this text is read: their slots are slots
        return check_clp(text, path, allowed=frozenset(self._functions) | frozenset(extra),
                         deffunctions=frozenset(own), templates=templates, present=frozenset(templates))

    def _assert_kb_facts(self, env: clips.Environment, kb) -> None:
        try:
            node_t = env.find_template("taxonomy-node")
            link_t = env.find_template("causal-link")
        except LookupError as exc:
            raise ClipsError("the rule files define no taxonomy-node/causal-link template "
                             "(is 00-templates.clp among them?)", path=str(getattr(kb, "root", "<kb>")),
                             code="KB302") from exc
        try:
            attr_t = env.find_template("taxonomy-attribute")
        except LookupError:
            attr_t = None
        sym = clips.Symbol
        for node in kb.taxonomy.nodes.values():
            _unpin(node_t.assert_fact(name=sym(node.name), parent=sym(node.parent or "nil"),
                                      family=sym(node.family), level=int(node.level),
                                      description=str(node.description or "")))
            sets = list(getattr(node, "attribute_sets", ()) or ())
            if not sets and getattr(node, "attributes", None):
                sets = [node.attributes]
            if attr_t is not None:
                for number, attrs in enumerate(sets, start=1):
                    for attribute, value in sorted(attrs.items()):
                        _unpin(attr_t.assert_fact(node=sym(node.name), set=number,
                                                  attribute=sym(str(attribute)), value=sym(str(value))))
        for link in kb.causal:
            _unpin(link_t.assert_fact(
                cause=sym(link.cause), effect=sym(link.effect), weight=float(link.weight),
                supports=[sym(f"{e.sensor}={e.value}") for e in link.supports],
                excludes=[sym(f"{e.sensor}={e.value}") for e in link.excludes]))

    def _world_facts(self) -> list[dict]:
        return [f for f in self.facts() if f["__template"] not in KB_TEMPLATES]

    def _assert_carried(self, env: clips.Environment, facts: Sequence[dict]) -> None:
        problems = []
        writer = _Writer(env)
        modes: dict[str, dict[str, int]] = {}
        for fact in facts:
            name = fact["__template"]
            slots = {k: v for k, v in fact.items() if not k.startswith("__")}
            try:
                if "implied" in slots and len(slots) == 1:
                    _unpin(env.assert_string(f"({name} {format_value(slots['implied'])})"))
                else:
                    self._assert_into(env, writer, modes, name, slots)
            except (LookupError, KeyError, TypeError, ValueError, clips.CLIPSError) as exc:
                problems.append(Diagnostic("<world model>", None, "KB308",
                                           f"fact {name} f-{fact['__index']} cannot be carried "
                                           f"into the reloaded rules: {exc}"))
        if problems:
            raise ClipsError(diagnostics=problems)

    def _replay_known(self) -> None:
        rec = self._recorder
        if rec is not None:
            for ptr in self._fact_ptrs():
                rec.hold(lib.FactIndex(ptr), ptr)

    # -- Python functions ----------------------------------------------------------

    def define_function(self, name: str, fn: Callable) -> None:
        """Register ``fn`` as CLIPS function ``name`` (kept across reloads; allowed
        by the safety check)."""
        self._functions[name] = fn
        self._env.define_function(self._wrap(name, fn), name)

    @property
    def functions(self) -> frozenset[str]:
        return frozenset(self._functions)

    def _wrap(self, name: str, fn: Callable) -> Callable:
        errors = self._callback_errors

        def call(*args):
            try:
                return fn(*[to_python(a) for a in args])
            except Exception as exc:
                errors.append((name, exc))
                raise

        call.__name__ = name
        return call

    # -- facts ---------------------------------------------------------------------

    def _modes(self, env: clips.Environment, cache: dict, template: str) -> dict[str, int]:
        modes = cache.get(template)
        if modes is None:
            tpl = env.find_template(template)  # LookupError if unknown
            modes = {s.name: _slot_mode(s.types) for s in tpl.slots}
            cache[template] = modes
        return modes

    def _assert_into(self, env, writer: _Writer, cache: dict, template: str, slots: dict,
                     set_template: bool = True) -> int:
        modes = self._modes(env, cache, template)
        builder = environment_builder(env._env, "fact")
        # A fact builder keeps its template after FBAssert: a batch of facts of
        # one template sets it once (set_template=False for the next ones).
        if set_template and lib.FBSetDeftemplate(builder, template.encode()) != lib.FBE_NO_ERROR:
            raise LookupError(f"template '{template}' not found")
        for slot, value in slots.items():
            mode = modes.get(slot)
            if mode is None:
                lib.FBAbort(builder)
                raise KeyError(f"template '{template}' has no slot '{slot}'")
            ret = lib.FBPutSlot(builder, slot.encode(), writer.value(value, mode))
            if ret != lib.PSE_NO_ERROR:
                lib.FBAbort(builder)
                err = clips.common.PUT_SLOT_ERROR[ret](slot)
                raise type(err)(f"{template}: {err.args[0]} (value {value!r})")
        fact = lib.FBAssert(builder)
        if fact == ffi.NULL:
            raise EngineError(f"CLIPS refused the {template} fact {slots!r}: "
                              f"{''.join(self._capture.errors).strip()}")
        index = lib.FactIndex(fact)
        rec = self._recorder
        if rec is not None and env is self._env:
            rec.hold(index, fact)
        return index

    def assert_fact(self, template: str, **slots) -> int:
        """Assert one template fact; returns its fact index.

        A Python ``str`` goes into a SYMBOL-typed slot as a symbol, into a
        STRING-typed slot as a string, and into an untyped slot as a symbol when
        it is one word, else as a string. Lists become multifields.
        Raises LookupError (unknown template), KeyError (unknown slot),
        TypeError/ValueError (value refused by the slot's constraints).
        """
        return self._assert_into(self._env, self._writer, self._slot_modes, template, slots)

    def assert_facts(self, facts: Iterable[tuple[str, dict]]) -> list[int]:
        """Assert many ``(template, slots)`` facts; returns their indices."""
        env, writer, cache, put = self._env, self._writer, self._slot_modes, self._assert_into
        out, last = [], None
        for t, s in facts:
            out.append(put(env, writer, cache, t, s, t != last))
            last = t
        return out

    def assert_string(self, text: str, *, trust: bool | None = None) -> int:
        """Assert a fact written in CLIPS syntax, e.g. ``(open door)``.

        CLIPS calls the functions nested in the text (``(x (remove "f"))``
        deletes a file), so unless trusted the text is safety-checked as a
        fact first (ClipsError with the diagnostics)."""
        trust = self.trust if trust is None else trust
        if not trust:
            diags = self.check_text(f"(deffacts cellsup-assert-string {text})", "<assert_string>")
            if diags:
                raise ClipsError(diagnostics=diags)
        fact = self._env.assert_string(text)
        index = fact.index
        if self._recorder is not None:
            self._recorder.hold(index, fact._fact)
        _unpin(fact)
        return index

    def _fact_ptrs(self):
        """C pointers of the environment's facts, in fact-list order."""
        e = self._env._env
        ptr = lib.GetNextFact(e, ffi.NULL)
        while ptr != ffi.NULL:
            yield ptr
            ptr = lib.GetNextFact(e, ptr)

    def _find(self, index: int):
        ptr = _trace.find_fact(self._env._env, index)
        if ptr is None:
            raise LookupError(f"no fact f-{index}")
        return ptr

    def retract(self, index: int | Iterable[int]) -> None:
        """Retract one fact by index, or many in one pass (LookupError if missing)."""
        if isinstance(index, int):
            wanted = {index}
        else:
            wanted = set(index)
        found = []
        e = self._env._env
        ptr = lib.GetNextFact(e, ffi.NULL)
        while ptr != ffi.NULL and len(found) < len(wanted):
            if lib.FactIndex(ptr) in wanted:
                found.append(ptr)
            ptr = lib.GetNextFact(e, ptr)
        if len(found) < len(wanted):
            missing = sorted(wanted - {lib.FactIndex(p) for p in found})
            raise LookupError(f"no fact f-{missing[0]}")
        # Held while retracting: one retraction may retract (and let CLIPS free)
        # another of them through logical support; Retract skips a retracted fact.
        for ptr in found:
            lib.RetainFact(ptr)
        failed = None
        try:
            for ptr in found:
                if self._recorder is not None:
                    self._recorder.forget(lib.FactIndex(ptr))
                if lib.Retract(ptr) != lib.RE_NO_ERROR and failed is None:
                    failed = lib.FactIndex(ptr)
        finally:
            for ptr in found:
                lib.ReleaseFact(ptr)
            self._flush_garbage(self._env)
        if failed is not None:
            raise EngineError(f"CLIPS could not retract f-{failed}: "
                              f"{''.join(self._capture.errors).strip()}")

    def modify(self, index: int, **slots) -> int:
        """Change slots of a template fact in place (CLIPS 6.4 keeps its index)."""
        ptr = self._find(index)
        name = ffi.string(lib.DeftemplateName(lib.FactDeftemplate(ptr))).decode()
        modes = self._modes(self._env, self._slot_modes, name)
        # A modifier of its own for each modify, not clipspy's one per environment:
        # re-pointing that one (FMSetFact) at a fact of a template with another
        # slot count corrupts CLIPS's memory accounting, which DestroyEnvironment
        # then reports as "not fully deallocated". Creating one costs ~0.3 us.
        mod = lib.CreateFactModifier(self._env._env, ptr)
        if mod == ffi.NULL:
            raise EngineError(f"cannot modify f-{index}")
        try:
            for slot, value in slots.items():
                if slot not in modes:
                    raise KeyError(f"template '{name}' has no slot '{slot}'")
                ret = lib.FMPutSlot(mod, slot.encode(), self._writer.value(value, modes[slot]))
                if ret != lib.PSE_NO_ERROR:
                    err = clips.common.PUT_SLOT_ERROR[ret](slot)
                    raise type(err)(f"{name}: {err.args[0]} (value {value!r})")
            new = lib.FMModify(mod)
        finally:
            lib.FMDispose(mod)
        if new == ffi.NULL:
            raise EngineError(f"CLIPS refused to modify f-{index}: {''.join(self._capture.errors).strip()}")
        if self._recorder is not None:
            self._recorder.forget(index)
            self._recorder.hold(lib.FactIndex(new), new)
        return lib.FactIndex(new)

    def facts(self, template: str | None = None) -> list[dict]:
        """The facts as plain dicts ``{"__template", "__index", **slots}``; an
        ordered fact has its values under ``"implied"``.

        >>> eng = Engine(record=False)
        >>> eng.build('(deftemplate world (slot relation) (multislot args))')
        >>> eng.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
        1
        >>> eng.facts("world")
        [{'__template': 'world', '__index': 1, 'relation': 'holding', 'args': ['robot-1', 'part-1']}]
        """
        # Walks the C fact list directly: clipspy's Fact objects cost more than the dicts.
        e, cache = self._env._env, self._tpl_slots
        v = ffi.new("CLIPSValue *")
        out = []
        if template is None:
            ptr = lib.GetNextFact(e, ffi.NULL)
            while ptr != ffi.NULL:
                out.append(_fact_dict_ptr(e, ptr, cache, v))
                ptr = lib.GetNextFact(e, ptr)
        else:
            tpl = lib.FindDeftemplate(e, template.encode())
            if tpl == ffi.NULL:
                return []
            ptr = lib.GetNextFactInTemplate(tpl, ffi.NULL)
            while ptr != ffi.NULL:
                out.append(_fact_dict_ptr(e, ptr, cache, v))
                ptr = lib.GetNextFactInTemplate(tpl, ptr)
        return out

    def _parse_fact(self, index: int, tokens: list[str], base: dict | None = None) -> dict:
        """A fact from the watch trace's printed form back to a dict (``base``: the
        fact before a modify, whose unchanged slots CLIPS prints as ``...``)."""
        toks = [t for t in tokens if t != "..."]
        if len(toks) < 3 or toks[0] != "(":
            return {"__index": index, "__text": " ".join(tokens)}
        name = toks[1]
        fact: dict = dict(base) if base else {"__template": name, "__index": index}
        if toks[2] != "(" and not base:
            fact["implied"] = [_atom_value(t) for t in toks[2:-1]]
            return fact
        try:
            multi = self._multislots(name)
        except LookupError:
            multi = frozenset()
        i = 2
        while i < len(toks) and toks[i] == "(":
            slot = toks[i + 1]
            j = i + 2
            vals = []
            while j < len(toks) and toks[j] != ")":
                vals.append(_atom_value(toks[j]))
                j += 1
            fact[slot] = vals if slot in multi else (vals[0] if vals else None)
            i = j + 1
        return fact

    def _forget_templates(self) -> None:
        """Drop what is cached about templates: they may have been redefined."""
        self._tpl_slots.clear()
        self._multi_cache.clear()

    def _multislots(self, template: str) -> frozenset[str]:
        multi = self._multi_cache.get(template)
        if multi is None:
            tpl = self._env.find_template(template)
            multi = self._multi_cache[template] = frozenset(s.name for s in tpl.slots if s.multifield)
        return multi

    # -- running -------------------------------------------------------------------

    def run(self, limit: int | None = None) -> int:
        """Fire up to ``limit`` activations (all when None); returns how many fired.

        Raises CallbackError if a Python function called from a rule raised
        (``__cause__`` is the original exception), EngineError if CLIPS reported
        a run-time error in a rule action.
        """
        env, cap = self._env, self._capture
        self._callback_errors.clear()
        env.clear_error_state()
        cap.errors.clear()
        budget = self.max_firings
        if limit is not None and limit < 0:  # CLIPS's (run -1): no limit
            limit = None
        capped = budget is not None and (limit is None or limit > budget)
        if capped:
            limit = budget
        rec = self._recorder
        _sandbox.run_started()
        try:
            n = self._fire(env, cap, rec, limit)
        finally:
            _sandbox.run_ended()
        self._raise_run_errors()
        if capped and n >= budget:
            nxt = lib.GetNextActivation(env._env, ffi.NULL)
            if nxt != ffi.NULL:
                rule = ffi.string(lib.ActivationRuleName(nxt)).decode()
                file = self._file_of_rule(rule)
                raise BudgetError(
                    f"the run was stopped after {n} rule firings, its budget: rule '{rule}' (of "
                    f"{file or 'the rules typed in'}) was about to fire again, so the rules do not "
                    f"come to rest", rule=rule, file=file)
        return n

    def _fire(self, env, cap, rec, limit: int | None) -> int:
        if rec is None:
            return env.run(limit)
        # (watch facts) through a function call builder: the same command
        # without parsing text, 2 us instead of ~60 us, twice per run
        e = env._env
        fcb = lib.CreateFunctionCallBuilder(e, 1)
        try:
            arg, out = ffi.new("CLIPSValue *"), ffi.new("CLIPSValue *")
            arg.value = lib.CreateSymbol(e, b"facts")
            lib.FCBAppend(fcb, arg)
            lib.FCBCall(fcb, b"watch", out)
            try:
                return rec.run(env, limit, cap.write, lambda: bool(self._callback_errors))
            finally:
                lib.FCBCall(fcb, b"unwatch", out)
        finally:
            lib.FCBDispose(fcb)

    def _file_of_rule(self, rule: str) -> str | None:
        return next((f for f, names in self.rules_by_file.items() if rule in names), None)

    def _raise_run_errors(self) -> None:
        cap = self._capture
        if self._callback_errors:
            name, exc = self._callback_errors[0]
            self._callback_errors.clear()
            self._env.clear_error_state()
            rule = _halted_rule("".join(cap.errors))
            cap.errors.clear()
            where = f" in the actions of rule '{rule}'" if rule else ""
            raise CallbackError(f"Python function '{name}'{where} raised "
                                f"{type(exc).__name__}: {exc}", function=name, rule=rule) from exc
        text = "".join(cap.errors)
        cap.errors.clear()
        if re.search(r"\[[A-Z]+\d+\]", text):
            msg = " ".join(line.strip() for line in text.strip().splitlines() if line.strip())
            raise EngineError(f"CLIPS run-time error: {msg}")

    def reset(self) -> None:
        """CLIPS ``(reset)``, then the KB facts again (world facts are gone)."""
        if self._recorder is not None:
            self._recorder.close()
        self._env.reset()
        if self._kb is not None:
            self._assert_kb_facts(self._env, self._kb)
        if self._recorder is not None:
            self._fresh_recorder()

    def build(self, construct: str, *, trust: bool | None = None) -> None:
        """Add one construct (safety-checked unless trusted). Not atomic with the KB
        files: the construct lives until the next reload."""
        trust = self.trust if trust is None else trust
        if not trust:
            diags = self.check_text(construct, "<build>")
            if diags:
                raise ClipsError(diagnostics=diags)
        cap = self._capture
        cap.errors.clear()
        self._forget_templates()
        self._note_constructs(construct)
        try:
            self._env.build(construct)
        except clips.CLIPSError as exc:
            diags = clips_diagnostics("".join(cap.errors), "<build>")
            raise ClipsError(diagnostics=diags or [Diagnostic("<build>", None, "KB300", str(exc))]) from exc
        finally:
            cap.errors.clear()

    def eval(self, expression: str, *, raw: bool = False) -> Any:
        """Evaluate a CLIPS expression (unchecked: for trusted callers); the
        value as plain Python, or as clipspy gives it with ``raw=True``."""
        self._forget_templates()  # e.g. (undeftemplate ...) or (clear)
        self._note_constructs(expression)
        try:
            value = self._env.eval(expression)
        finally:
            if self._recorder is not None and _RESTARTS_FACTS.search(expression):
                # fact indices start again at 1: what the recorder holds is stale
                self._recorder.close()
                self._fresh_recorder()
        return value if raw else to_python(value)

    def take_output(self) -> str:
        """CLIPS output (printout, messages) since the last call."""
        return self._capture.take()

    def clear_firings(self) -> None:
        self.firings.clear()

    # -- summaries -----------------------------------------------------------------

    def templates(self) -> list[str]:
        return [t.name for t in self._env.templates() if not t.implied and t.name != "initial-fact"]

    def rules(self) -> list[str]:
        return [r.name for r in self._env.rules()]

    def summary(self) -> dict:
        """What the environment holds, as plain data (for ``kb load``)."""
        counts: dict[str, int] = {}
        for ptr in self._fact_ptrs():
            name = ffi.string(lib.DeftemplateName(lib.FactDeftemplate(ptr))).decode()
            counts[name] = counts.get(name, 0) + 1
        return {
            "files": [str(p) for p in self._files],
            "templates": self.templates(),
            "rules": self.rules(),
            "functions": [f.name for f in self._env.functions()],
            "globals": [g.name for g in self._env.globals()],
            "facts": dict(sorted(counts.items())),
        }


def _construct_pieces(text: str) -> list[tuple[int, str]]:
    """Checked ``text`` cut into its top-level constructs, each with the line it
    starts on (the text of each costs its own length, whatever its line)."""
    from kb.clp import top_level_forms

    return [(line, text[start:end]) for start, end, line, _ in top_level_forms(text)]


def builtin_rule_files() -> list[Path]:
    """The built-in ``kb/rules/*.clp``, in load order."""
    from importlib.resources import files

    return sorted(Path(str(files("kb"))).joinpath("rules").glob("*.clp"))


def _halted_rule(text: str) -> str | None:
    m = re.search(r"actions of defrule '?([^'\s]+?)'?\.?\s", text + " ")
    return m.group(1) if m else None
