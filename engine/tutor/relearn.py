"""Re-learning from the tutor (paper §IV-D): nominal bands, examples from answers, learning, hot-loaded rules.

- **Nominal training**: each operation is run N times on the cell; the traces
  give the operation's nominal band (``learning.band.NominalBand``), which the
  low-level monitor then watches on every sample.
- **Provoked-error training**: errors are provoked as in the paper's training
  (objects in the arm's path, misplaced parts ...); each labelled episode is
  an example in the example store.
- **Learning**: SKIL learns a concept hierarchy per operation from the
  store's examples; it is exported as ``.clp`` rules and hot-loaded into the
  running engine atomically: the new file is checked in a throwaway
  environment first and only then replaces the old one, so a bad rule file
  leaves the old rules in place.
- **Tutoring**: a failure the rules could not classify is put to the
  operator; the answer becomes a new example (``source`` ``operator``), and
  after ``relearn_after`` new examples of an operation it is re-learned.
"""
from __future__ import annotations

import logging
import os
import time
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from kb.errors import CellsupError
from learning.band import NominalBand
from learning.export import export_rules
from learning.features import FeatureExtractor
from learning.skil import Skil
from learning.store import Example

__all__ = ["Trainer", "LearnResult"]

log = logging.getLogger(__name__)


class LearnResult(dict):
    """``{"operation", "path", "rules", "n_examples", "statistics", "seconds", "loaded"}``."""


class Trainer:
    """Collect examples, learn rules per operation and hot-load them into ``engine``.

    Parameters
    ----------
    kb : the ``KnowledgeBase`` (domain specifications per operation).
    engine : the running ``engine.clips.Engine``.
    store : a ``learning.store.ExampleStore``.
    out_dir : where the learned ``learned-<operation>.clp`` files are written.
    relearn_after : re-learn an operation after this many new operator examples (0: never).
    k : band width in standard deviations for nominal bands.
    """

    def __init__(self, kb: Any, engine: Any, store: Any, out_dir: str | Path, *, relearn_after: int = 3,
                 k: float = 3.0, learner: Callable | None = None) -> None:
        self.kb = kb
        self.engine = engine
        self.store = store
        self.out_dir = Path(out_dir)
        self.relearn_after = int(relearn_after)
        self.k = float(k)
        self._learner = learner
        self.learned: dict[str, Path] = {}
        self.models: dict[str, Any] = {}
        self._pending: dict[str, int] = {}
        self.bands: dict[str, Any] = {}

    # ------------------------------------------------------------------ features
    def extractor(self, operation: str):
        spec = self.kb.domain_for(operation)
        fs = getattr(spec, "features", None)
        if fs is not None:
            return FeatureExtractor(n_windows=fs.n_windows, slopes=fs.slopes, monotonicity=fs.monotonicity)
        return FeatureExtractor()

    # ------------------------------------------------------------------ nominal training
    def fit_bands(self, traces_by_op: dict[str, list[np.ndarray]]) -> dict[str, Any]:
        """Nominal bands from nominal traces (each operation's traces cut to the shortest)."""
        for op, traces in traces_by_op.items():
            if len(traces) < 2:
                log.warning("operation %s: %d nominal trace(s), need 2 for a band", op, len(traces))
                continue
            n = min(len(t) for t in traces)
            band = NominalBand.fit(np.stack([np.asarray(t, dtype=float)[:n] for t in traces]), k=self.k)
            # With a handful of runs the standard deviation of one sample is itself noisy (from
            # 8 runs it ranges over a factor 4 for a stationary noise): each channel's std is
            # floored at its median over the samples, so one lucky sample is not a tight spot.
            floor = np.median(band.std, axis=0)
            self.bands[op] = NominalBand(band.mean, np.maximum(band.std, floor[None, :]), band.k,
                                         band.channels, band.n_runs)
        return dict(self.bands)

    # ------------------------------------------------------------------ examples
    def add_example(self, operation: str, label: str, attributes: dict, window: np.ndarray,
                    trace: np.ndarray | None, *, source: str, seed: int | None = None,
                    meta: dict | None = None) -> int:
        return self.store.add(Example(operation=operation, label=label, attributes=dict(attributes),
                                      window=np.asarray(window, dtype=float),
                                      trace=None if trace is None else np.asarray(trace, dtype=float),
                                      source=source, seed=seed, meta=dict(meta or {})))

    def _domain_attributes(self, operation: str, attributes: dict) -> dict[str, str]:
        spec = self.kb.domain_for(operation)
        if spec is None:
            return dict(attributes)
        return {a: v for a, v in attributes.items() if a in spec.attributes and v in spec.attributes[a]}

    def add_operator_example(self, operation: str, attributes: dict, window: np.ndarray,
                             trace: np.ndarray | None, *, episode: str = "") -> dict:
        """The operator's classification of a failure becomes one example; maybe re-learn.

        Returns ``{"operation", "added", ...}``: with ``added`` True also ``example`` (the
        store's id), ``label``, ``attributes``, ``pending`` and, when re-learned, ``relearned``
        (the :meth:`learn` result, ``loaded`` False when the rules could not be made or
        loaded: the old ones stay); with ``added`` False a ``reason``. Nothing is added
        for a classification that names no value of the operation's classification
        attributes (a system fault, say): an example without labels would teach the
        learner nothing but to unlearn what it knew.
        """
        spec = self.kb.domain_for(operation)
        attrs = self._domain_attributes(operation, attributes)
        dropped = sorted(set(attributes) - set(attrs))
        if dropped:
            log.warning("operator example for %s: %s not in the operation's domain, left out", operation,
                        ", ".join(f"{a}={attributes[a]}" for a in dropped))
        if spec is not None and not attrs:
            return {"operation": operation, "added": False,
                    "reason": f"the classification gives no value of {operation}'s classification attributes"}
        label = (spec.label_for(attrs) if spec is not None else None) or \
            "_".join(v for _, v in sorted(attrs.items())) or "operator"
        window = np.asarray(window, dtype=float)
        if not np.all(np.isfinite(window)):
            return {"operation": operation, "added": False, "reason": "the trace holds non-finite samples"}
        ex_id = self.add_example(operation, label, attrs, window, trace, source="operator",
                                 meta={"episode": episode})
        self._pending[operation] = self._pending.get(operation, 0) + 1
        info: dict = {"operation": operation, "example": ex_id, "label": label, "attributes": attrs,
                      "pending": self._pending[operation], "added": True}
        if dropped:
            info["dropped"] = {a: attributes[a] for a in dropped}
        if not (self.relearn_after and self._pending[operation] >= self.relearn_after):
            return info
        if spec is None and self._learner is None:
            # SKIL learns over a domain's attributes (kb/domains/): kept for when one is written.
            info["not_learned"] = f"no classification domain for {operation} in the KB (kb/domains/)"
            return info
        try:
            info["relearned"] = dict(self.learn(operation))
        except (ValueError, ArithmeticError, CellsupError) as exc:
            # A supervised run must go on with the rules it has: learning is a bonus here.
            log.warning("re-learning %s failed, old rules kept: %s", operation, exc)
            info["relearned"] = {"operation": operation, "loaded": False, "rules": None,
                                 "diagnostics": [f"learning failed: {exc}"]}
        return info

    # ------------------------------------------------------------------ learning
    def learn(self, operation: str) -> LearnResult:
        """Learn ``operation``'s rules from the store, export, check, and hot-load them atomically.

        On a rule file the engine refuses, the old rules stay loaded and the
        result says ``loaded: False`` with the diagnostics.
        """
        t0 = time.perf_counter()
        ds = self.store.dataset(operation)
        spec = self.kb.domain_for(operation)
        fx = self.extractor(operation)
        X = fx.transform(ds.traces)
        attrs = []
        for label, a in zip(ds.labels, ds.attributes):
            a = self._domain_attributes(operation, a) if a else {}
            if not a and spec is not None and label in spec.label_map:
                a = dict(spec.label_map[label])
            attrs.append(a)
        model = (self._learner or (lambda s: Skil(s)))(spec).fit(X, attributes=attrs)
        text = export_rules(model, operation, fx.names_, operation=operation,
                            header=f"operation {operation}: {len(ds.labels)} examples from {ds.source}")
        result = LearnResult(operation=operation, n_examples=len(ds.labels), statistics=model.statistics(),
                             rules=model.statistics().get("rules"))
        result.update(self.install(operation, text))
        if result["loaded"]:
            # the model whose rules are running (a refused one is not: plots and reports use this)
            self.models[operation] = model
        result["seconds"] = round(time.perf_counter() - t0, 4)
        self._pending[operation] = 0
        log.info("learned %s: %s rules from %d examples (%s)", operation, result["rules"],
                 result["n_examples"], "loaded" if result["loaded"] else "NOT loaded")
        return result

    def install(self, operation: str, text: str) -> dict:
        """Write ``text`` as ``learned-<operation>.clp`` and hot-load it; atomic.

        ``text`` is used as given: :meth:`learn` exports it scoped to the operation
        (``learning.export.export_rules(..., operation=)``).
        """
        final = self.out_dir / f"learned-{operation}.clp"
        tmp = self.out_dir / f".learned-{operation}.clp.new"
        try:
            self.out_dir.mkdir(parents=True, exist_ok=True)
            _write_new(tmp, text)
        except OSError as exc:
            # Nothing written, nothing loaded: the rules running stay (a run is not stopped by it).
            log.warning("cannot write learned rules for %s: %s", operation, exc)
            return {"path": str(final), "loaded": False,
                    "diagnostics": [f"{final}: cannot write the learned rules: {exc.strerror or exc}"]}
        current = [Path(p) for p in getattr(self.engine, "files", [])]
        # The operation's new rules replace its old ones wherever those came from (the KB's
        # kb/learned/learned-<operation>.clp too): two rule sets for one operation would
        # both classify its deviations.
        others = [p for p in current if p.resolve() != final.resolve() and p.name != final.name]
        diags = self.engine.check_files(others + [tmp])
        if diags:
            tmp.unlink()
            log.warning("learned rules for %s refused: %s", operation, "; ".join(map(str, diags)))
            return {"path": str(final), "loaded": False, "diagnostics": [str(d) for d in diags]}
        try:
            old = final.read_text(encoding="utf-8") if final.exists() else None
            os.replace(tmp, final)
        except (OSError, UnicodeDecodeError) as exc:
            tmp.unlink(missing_ok=True)
            log.warning("cannot replace %s: %s", final, exc)
            return {"path": str(final), "loaded": False,
                    "diagnostics": [f"{final}: cannot replace the learned rules: {exc}"]}
        try:
            self.engine.reload_rules(others + [final])
        except Exception as exc:
            # Put the previous file back so the disk matches the rules still running.
            if old is None:
                final.unlink()
            else:
                _write_new(tmp, old)
                os.replace(tmp, final)
            log.warning("hot-load of %s failed, old rules kept: %s", final, exc)
            return {"path": str(final), "loaded": False, "diagnostics": [str(exc)]}
        self.learned[operation] = final
        return {"path": str(final), "loaded": True}

    def learn_all(self, operations: Iterable[str]) -> list[LearnResult]:
        return [self.learn(op) for op in operations]


def _write_new(path: Path, text: str) -> None:
    """Write ``text`` into a new file ``path``, never through a link planted there
    (whatever is at that name is taken away first; the file is made exclusively)."""
    try:
        path.unlink()
    except FileNotFoundError:
        pass
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
