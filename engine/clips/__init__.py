"""The CLIPS side of cellsup: one :class:`Engine` over a ``clips.Environment``.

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
  asserted and retracted. They come from CLIPS's own callbacks (before each
  rule's actions, and for each fact asserted or retracted), with the facts
  read from CLIPS as they change, never from printed text: what a rule prints
  is output (see :mod:`engine.clips.recorder`). With ``record=False`` only the
  fact list's index is kept.
* **Trial loads.** Checked text may still crash, hang or exhaust CLIPS: it is
  loaded first in a confined child process under a time and memory budget
  (:mod:`engine.clips.sandbox`, which also holds the guardian of ``cellsup run``).
* **Run budgets.** One :meth:`Engine.run` stops after ``max_firings`` firings, and
  a watchdog thread halts it after ``max_seconds``, even inside an action that
  never ends (:mod:`engine.clips.budget`); both raise a ``BudgetError`` naming the rule.

The parts, one module each: ``engine`` (the :class:`Engine`), ``values``
(Python <-> CLIPS values), ``messages`` (CLIPS's messages and the routers), ``facts`` (reading and writing facts), ``loading`` (checked
text, construct by construct), ``recorder`` (the firing recorder),
``sandbox`` (trial loads and the guardian), ``budget`` (the run budgets), ``shell`` (the ``kb shell`` prompt) and ``_capi``, the
only module that reaches below clipspy's public API.

>>> from engine.clips import Engine
>>> Engine(record=False).eval("(+ 1 2)")
3
"""
from __future__ import annotations

from ..errors import BudgetError, CallbackError, ClipsError, EngineError
from .engine import KB_TEMPLATES, Engine
from .loading import builtin_rule_files
from .messages import clips_diagnostics, escape_controls
from .recorder import Firing
from .sandbox import LoadBudget, probe_load
from .values import format_value

__all__ = ["Engine", "Firing", "KB_TEMPLATES", "EngineError", "ClipsError", "CallbackError", "BudgetError",
           "LoadBudget", "probe_load", "builtin_rule_files", "clips_diagnostics", "escape_controls",
           "format_value"]
