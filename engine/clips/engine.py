"""The CLIPS engine: one :class:`Engine` over a ``clips.Environment``, composed of
the parts of this package (messages and routers, facts, loading, the firing
recorder, the trial load in a child).

What it holds and guarantees (atomic loads, safe loading, no silent callback
failures, captured output, firing records) is told in :mod:`engine.clips`.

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

import logging
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import clips

from kb.errors import Diagnostic

from ..errors import ClipsError, EngineError
from .. import guardian
from . import budget, guards, loading, sandbox
from .blame import Running
from .facts import FactList, assert_carried, assert_kb_facts, flush_garbage
from .messages import Capture, capture_of, clips_diagnostics, fresh_env, raise_run_errors, wrap_callback
from .recorder import AVAILABLE as _RECORDING, Firing, Recorder, calls_read, record_run
from .patterns import slot_constants
from .values import to_python

__all__ = ["Engine", "KB_TEMPLATES"]

log = logging.getLogger(__name__)

# Templates whose facts the engine derives from the KB object; everything else
# is world-model state that survives a reload.
KB_TEMPLATES = frozenset({"taxonomy-node", "taxonomy-attribute", "causal-link", "initial-fact"})

_KEEP = object()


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
    load_budget : LoadBudget or None
        Budget of an unchecked load's trial in a child process (None: no trial).
    max_firings, max_seconds, max_memory_mib : int, float, float or None
        The budgets of one :meth:`run` (None: no limit): rule firings, wall-clock
        seconds, memory added to what CLIPS holds in MiB; see the attributes.
    """

    def __init__(self, kb=None, *, trust: bool = False, record: bool = True,
                 load_budget: "sandbox.LoadBudget | None" = sandbox.LoadBudget(),
                 max_firings: int | None = 100_000, max_seconds: float | None = budget.RUN_SECONDS,
                 max_memory_mib: float | None = budget.RUN_MEMORY_MIB):
        self.trust = trust
        #: budget of an unchecked load's trial in a child process (None: no trial)
        self.load_budget = load_budget
        #: rule firings one :meth:`run` may take before it is stopped (None: no limit)
        self.max_firings = max_firings
        #: wall-clock seconds one :meth:`run` may take before it is halted (None: no limit)
        self.max_seconds = max_seconds
        #: memory one :meth:`run` may add to what CLIPS holds before it is halted, MiB (None: no limit)
        self.max_memory_mib = max_memory_mib
        self.firings: list[Firing] = []
        self._record = record
        self._functions: dict[str, Callable] = {}
        self._callback_errors: list[tuple[str, BaseException]] = []
        self._files: list[Path] = []
        #: rule names per loaded .clp file, in load order
        self.rules_by_file: dict[str, list[str]] = {}
        self._loaded_rules_by_file: dict[str, list[str]] = {}
        self._kb = None
        self._recorder: Recorder | None = None
        self._may_read = False     # a loaded construct can read the terminal
        self._capture: Capture
        self._table: FactList | None = None
        self._input: list = [None]
        self._install(fresh_env(self._input))
        if kb is not None:
            self.load_kb(kb)

    # -- environment lifecycle ---------------------------------------------------

    @property
    def input(self):
        """The text stream ``read``/``readline`` of the rules read the terminal
        from (None, the default: end of input at once)."""
        return self._input[0]

    @input.setter
    def input(self, stream) -> None:
        self._input[0] = stream

    def _set_recorder(self, rec: Recorder | None) -> None:
        self._recorder = rec
        if self._table is not None:
            self._table.recorder = rec

    def _install(self, env: clips.Environment) -> None:
        """Make ``env`` the engine's environment (router, fact list and its
        index, recorder)."""
        if self._table is not None:
            self._table.untrack()
        self._env = env
        self._reads: dict[tuple[str, str], frozenset[str] | None] = {}   # see slot_values
        guards.install_guards(env)  # one call of str-cat, str-replace ... can make gigabytes
        self._running = Running(env)  # the rule CLIPS runs, for blame (never read from text)
        self._capture = capture_of(env)
        self._table = FactList(env, self._capture)
        self._table.track()
        # records come from CLIPS's callbacks: its printed trace stays off
        # (as it was when records were taken from it with record=False; the
        # Python objects this evaluation makes also leave the interpreter the
        # slack to report CLIPS running out of memory in a later load)
        env.eval("(unwatch rules)")
        env.eval("(unwatch facts)")
        if self._recorder is not None:
            self._recorder.close()
        self._set_recorder(self._new_recorder() if self._record else None)

    def _new_recorder(self) -> Recorder:
        if not _RECORDING:
            raise EngineError("this clipspy build does not export CLIPS's string-builder "
                              "and callback functions; firing records need them (use record=False)")
        rec = Recorder(self._env._env, self._table.read, self._table.live, self.firings)
        rec.may_read = self._may_read
        return rec

    def _note_constructs(self, text: str) -> None:
        """Remember when CLIPS text entering the engine can read the terminal (and forget
        which slot values the constructs read: they may change)."""
        self._reads.clear()
        if not self._may_read and calls_read(text):
            self._may_read = True
            if self._recorder is not None:
                self._recorder.may_read = True

    @property
    def env(self) -> clips.Environment:
        """The raw ``clips.Environment`` (for the shell and benches)."""
        # whoever holds the raw environment may change its templates, or build
        # a rule that reads the terminal
        self._table.forget_templates()
        self._note_constructs("(read)")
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
            self._set_recorder(self._new_recorder())
        elif not on:
            self._record = False
            if self._recorder is not None:
                self._recorder.close()
            self._set_recorder(None)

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
            rule_files = loading.builtin_rule_files()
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
        guardian.note_files(files)
        guardian.load_started()
        try:
            env = self._build_env(files, kb, trust=trust, carried=carried)
        except BaseException:
            guardian.note_files(self._files)  # the previous rules stay in use
            raise
        finally:
            guardian.load_ended()
        old = self._env
        self._may_read = self._built_may_read
        self._install(env)
        self._files = files
        self._kb = kb
        self.rules_by_file = self._loaded_rules_by_file
        flush_garbage(old)
        del old
        # a count, not facts(): that reads every slot of every fact
        log.info("loaded %d .clp files, %d facts", len(files), len(self._table.live))

    def _build_env(self, files: list[Path], kb, *, trust: bool | None,
                   carried: Sequence[dict] = ()) -> clips.Environment:
        """A new environment with ``files`` loaded, reset, and the KB's and the
        carried facts asserted; ClipsError with every diagnostic otherwise."""
        trust = self.trust if trust is None else trust
        texts, diags = loading.read_texts(files)
        if diags:
            raise ClipsError(diagnostics=diags)
        if not trust:
            self._check_texts(texts, kb, carried)
        env = fresh_env(self._input)
        cap = capture_of(env)
        cap.quiet = True
        for name, fn in self._functions.items():
            env.define_function(self._wrap(name, fn), name)
        lb = self.load_budget
        # the load, the reset and the engine's facts have the load's budgets here too
        with budget.loading(env, lb and lb.seconds, lb and lb.memory_mib, files) as watch:
            diags, by_file = loading.load_texts(env, cap, texts, trust=trust, watch=watch)
            if diags:
                raise ClipsError(diagnostics=diags)
            cap.errors.clear()
            env.reset()  # CLIPS's Reset returns nothing: it never raises
            self._populate(env, kb, carried)
        cap.quiet = False
        cap.errors.clear()
        self._loaded_rules_by_file = by_file
        self._built_may_read = any(calls_read(text) for _, text in texts)
        return env

    def _populate(self, env: clips.Environment, kb, carried: Sequence[dict]) -> None:
        """Assert the facts the engine adds after a reset: the KB's, then the carried ones."""
        if kb is not None:
            assert_kb_facts(env, kb)
        if carried:
            assert_carried(env, capture_of(env), carried)

    def _check_texts(self, texts: list[tuple[Path, str]], kb, carried: Sequence[dict]) -> None:
        """The safety check, then (with a load budget) the trial load in a child:
        what passed the check may still crash, hang or exhaust CLIPS."""
        diags = loading.safety_diagnostics(texts, self._functions)
        if diags:
            raise ClipsError(diagnostics=diags)
        if self.load_budget is None:
            return
        populate = None
        if kb is not None or carried:
            def populate(env):  # the engine's own facts, as the real load asserts them
                self._populate(env, kb, carried)
        fault = sandbox.probe_load([(str(p), [c for _, c in loading.construct_pieces(t)]) for p, t in texts],
                                   functions=tuple(self._functions),
                                   seconds=self.load_budget.seconds,
                                   memory_mib=self.load_budget.memory_mib, populate=populate)
        if fault is not None:
            raise ClipsError(diagnostics=[fault])

    def check_text(self, text: str, path: str = "<input>", *, extra: Iterable[str] = ()) -> list[Diagnostic]:
        """The safety check for text typed at the shell (``extra`` names more allowed functions)."""
        return loading.check_typed(self._env, text, path, frozenset(self._functions) | frozenset(extra))

    def _world_facts(self) -> list[dict]:
        return [f for f in self.facts() if f["__template"] not in KB_TEMPLATES]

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
        return wrap_callback(name, fn, self._callback_errors)

    # -- facts ---------------------------------------------------------------------

    def _matching(self, call=None):  # what asserts from Python make CLIPS evaluate (test CEs) has a budget too
        return budget.matching(self._env, self._capture, self._callback_errors, self.max_seconds,
                               self.rules_by_file, self.max_memory_mib, call)

    def assert_fact(self, template: str, **slots) -> int:
        """Assert one template fact; returns its fact index.

        A Python ``str`` goes into a SYMBOL-typed slot as a symbol, into a
        STRING-typed slot as a string, and into an untyped slot as a symbol when
        it is one word, else as a string. Lists become multifields.
        Raises LookupError (unknown template), KeyError (unknown slot),
        TypeError/ValueError (value refused by the slot's constraints).
        """
        with self._matching():
            return self._table.assert_fact(template, slots)

    def assert_facts(self, facts: Iterable[tuple[str, dict]]) -> list[int]:
        """Assert many ``(template, slots)`` facts; returns their indices."""
        with self._matching():
            return self._table.assert_facts(facts)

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
        with self._matching():
            return self._table.assert_string(text)

    def retract(self, index: int | Iterable[int]) -> None:
        """Retract one fact by index, or many in one pass (LookupError if missing)."""
        with self._matching():
            self._table.retract({index} if isinstance(index, int) else set(index))

    def modify(self, index: int, **slots) -> int:
        """Change slots of a template fact in place (CLIPS 6.4 keeps its index)."""
        with self._matching():
            return self._table.modify(index, slots)

    def slot_values(self, template: str, slot: str) -> frozenset[str] | None:
        """The values of ``template``'s ``slot`` that the loaded rules, functions and handlers
        can read (:func:`~engine.clips.patterns.slot_constants`), or None: any value may be
        read. A fact with another value there takes part in no match."""
        key = (template, slot)
        if key not in self._reads:
            self._reads[key] = slot_constants(self._env, template, slot)
        return self._reads[key]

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
        return self._table.facts(template)

    # -- running -------------------------------------------------------------------

    def run(self, limit: int | None = None) -> int:
        """Fire up to ``limit`` activations (all when None); returns how many fired.

        Raises CallbackError if a Python function called from a rule raised
        (``__cause__`` is the original exception), EngineError if CLIPS reported
        a run-time error in a rule action, BudgetError when the rules do not come
        to rest within :attr:`max_firings`, do not end within :attr:`max_seconds`
        or take more than :attr:`max_memory_mib` of memory.
        """
        env, cap = self._env, self._capture
        self._callback_errors.clear()
        env.clear_error_state()
        cap.errors.clear()
        self._running.clear()
        most = self.max_firings
        if limit is not None and limit < 0:  # CLIPS's (run -1): no limit
            limit = None
        capped = most is not None and (limit is None or limit > most)
        if capped:
            limit = most
        rec, token = self._recorder, budget.WATCHDOG.arm(env._env, self.max_seconds, cap, self.max_memory_mib)
        guardian.run_started()
        try:
            if rec is None:
                n = env.run(limit)
            else:
                n = record_run(env, rec, limit, cap.write, lambda: bool(self._callback_errors) or token.expired)
        finally:
            guardian.run_ended()
            halted = budget.WATCHDOG.disarm(token)
        if halted:
            budget.raise_halted(env, cap, self._callback_errors, self.max_seconds, self.rules_by_file,
                                token.why, self.max_memory_mib, self._running)
        raise_run_errors(self._capture, self._callback_errors, self._env, self.rules_by_file, self._running)
        if capped and n >= most:
            budget.check_rest(env._env, n, self.rules_by_file)
        return n

    def reset(self) -> None:
        """CLIPS ``(reset)``, then the KB facts again (world facts are gone)."""
        with self._matching():
            self._env.reset()
            if self._kb is not None:
                assert_kb_facts(self._env, self._kb)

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
        self._table.forget_templates()
        self._note_constructs(construct)
        try:
            with self._matching("the construct built"):  # a rule built is matched against the facts there
                self._env.build(construct)
        except clips.CLIPSError as exc:
            diags = clips_diagnostics("".join(cap.errors), "<build>")
            raise ClipsError(diagnostics=diags or [Diagnostic("<build>", None, "KB300", str(exc))]) from exc
        finally:
            cap.errors.clear()

    def eval(self, expression: str, *, raw: bool = False) -> Any:
        """Evaluate a CLIPS expression (unchecked: for trusted callers); the
        value as plain Python, or as clipspy gives it with ``raw=True``."""
        self._table.forget_templates()  # e.g. (undeftemplate ...) or (clear)
        self._note_constructs(expression)
        with self._matching("the expression evaluated"):  # a function it calls may never end
            value = self._env.eval(expression)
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
        return loading.rule_names(self._env)

    def summary(self) -> dict:
        """What the environment holds, as plain data (for ``kb load``)."""
        return {
            "files": [str(p) for p in self._files],
            "templates": self.templates(),
            "rules": self.rules(),
            "functions": [f.name for f in self._env.functions()],
            "globals": [g.name for g in self._env.globals()],
            "facts": dict(sorted(self._table.counts().items())),
        }
