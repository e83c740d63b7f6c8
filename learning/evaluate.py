"""Evaluation: leave-one-out and k-fold error, the paper's tables, and Fig. 21.

:func:`cross_validate` refits a copy of the learner on each training split
and predicts the held-out examples. For SKIL an example counts as an error
when its predicted description misses or contradicts any attribute value it
is known to have (the paper's leave-one-out error of Table III); for CONDIS
when the class differs.

:func:`table` gives the figures of the paper's Tables I, III and V for a
fitted model (tree nodes, decisions, rules, decisions per rule, error rate,
and for SKIL the taxonomy nodes, leaves and interior nodes);
:func:`condis_table` runs the four CONDIS variants of Table I
(R1.1/R1.2 × R5.1/R5.2), plus SKIL when a spec is given.

:func:`value_errors` and :func:`plot_value_errors` give Fig. 21: per
attribute value, the error rate of the held-out examples that have it against
the number of training examples that have it.

>>> import numpy as np
>>> from learning.condis import Condis
>>> rng = np.random.default_rng(0)
>>> X = rng.normal(size=(40, 2)); y = np.where(X[:, 0] > 0, "a", "b")
>>> r = cross_validate(Condis(), X, y)
>>> r.n_examples, r.error_rate < 0.1
(40, True)
"""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from kb.fileio import save_figure

__all__ = ["CVResult", "ROW_LABELS", "condis_table", "cross_validate", "fold_ids", "format_risk_coverage", "format_table",
           "plot_risk_coverage", "plot_value_errors", "risk_coverage", "table", "value_errors"]

log = logging.getLogger(__name__)


def _clone(est):
    return type(est)(**est.get_params())


def _is_skil(est) -> bool:
    return hasattr(est, "predict_attributes")


@dataclass
class CVResult:
    """Outcome of a cross-validation run."""

    error_rate: float
    n_examples: int
    n_errors: int
    folds: int
    truth: list[dict[str, str]]
    predicted: list[dict[str, str]]
    fit_seconds: float
    statistics: dict = field(default_factory=dict)
    #: the settings the learner fitted on all examples grew its tree with (see ``settings()``)
    settings: dict = field(default_factory=dict)
    #: the settings of each fold's learner, in fold order (chosen on that fold's training examples)
    fold_settings: list = field(default_factory=list)
    #: per example, the held-out prediction's confidence (the learner's ``prediction_confidence``), when it has one
    confidence: list = field(default_factory=list)

    def settings_counts(self) -> dict[str, int]:
        """How many folds chose each setting (text as ``R1.2@0.975 R5.2 binary``), most chosen first."""
        counts: dict[str, int] = {}
        for s in self.fold_settings:
            key = _settings_key(s)
            counts[key] = counts.get(key, 0) + 1
        return dict(sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))

    def as_dict(self) -> dict:
        return {"error_rate": self.error_rate, "n_examples": self.n_examples, "n_errors": self.n_errors,
                "folds": self.folds, "fit_seconds": self.fit_seconds, **self.statistics,
                "settings": self.settings, "fold_settings": self.settings_counts()}


def _settings_key(s: Mapping) -> str:
    if s.get("members", 1) > 1:
        return f"vote of {s['members']} trees"
    stop = s.get("stop")
    stop = stop if isinstance(stop, str) else getattr(stop, "__name__", "custom")
    if stop == "R1.2":
        stop = f"R1.2@{s.get('confidence'):g}"
    tr = s.get("transform_features")
    tr = tr if isinstance(tr, str) else getattr(tr, "__name__", "custom")
    return f"{stop} {tr} {s.get('partition')}"


def _settings_of(est) -> dict:
    return dict(est.settings()) if hasattr(est, "settings") else {}


def fold_ids(n: int, folds: int | None, seed: int) -> np.ndarray:
    """The fold of each of ``n`` examples: leave-one-out when ``folds`` is None or >= n, else seeded k-fold."""
    if folds is None or folds >= n:
        return np.arange(n)
    if folds < 2:
        raise ValueError("folds must be at least 2 (or None for leave-one-out)")
    perm = np.random.default_rng(seed).permutation(n)
    ids = np.empty(n, dtype=np.intp)
    ids[perm] = np.arange(n) % folds
    return ids


def cross_validate(estimator, X, y=None, attributes: Sequence[Mapping[str, str]] | None = None,
                   folds: int | None = None, seed: int = 0,
                   progress: Callable[[], None] | None = None) -> CVResult:
    """Leave-one-out (``folds=None``) or k-fold error of ``estimator`` on ``X``.

    ``y`` are flat labels; for SKIL, ``attributes`` may replace them.
    ``progress`` is called after each fold (a progress bar's step).
    ``statistics`` of the result are those of the learner fitted on all examples.
    """
    X = np.asarray(X, dtype=np.float64)
    n = X.shape[0]
    skil = _is_skil(estimator)
    yv = None if y is None else np.asarray(y)
    if skil:
        full = _clone(estimator)
        full.fit(X, yv, attributes=attributes)
        truth = list(attributes) if attributes is not None else full._decompose(full.spec_, yv)
    else:
        full = _clone(estimator).fit(X, yv)
        truth = [{"class": str(v)} for v in yv]
    ids = fold_ids(n, folds, seed)
    k = int(ids.max()) + 1
    predicted: list[dict[str, str] | None] = [None] * n
    conf: list[float | None] = [None] * n
    fold_settings = []
    t_fit = 0.0
    for f in range(k):
        test = np.nonzero(ids == f)[0]
        train = np.nonzero(ids != f)[0]
        est = _clone(estimator)
        t0 = time.perf_counter()
        if skil:
            est.fit(X[train], None, attributes=[truth[i] for i in train])
            pred = est.predict_attributes(X[test])
        else:
            est.fit(X[train], yv[train])
            pred = [{"class": str(v)} for v in est.predict(X[test])]
        t_fit += time.perf_counter() - t0
        if hasattr(est, "prediction_confidence"):
            for i, c in zip(test.tolist(), est.prediction_confidence(X[test]).tolist()):
                conf[i] = float(c)
        fold_settings.append(_settings_of(est))
        for i, p in zip(test.tolist(), pred):
            predicted[i] = p
        if progress is not None:
            progress()
    wrong = sum(any(p.get(a) != v for a, v in t.items()) for t, p in zip(truth, predicted))
    stats = dict(full.statistics())
    stats["n_rules"] = stats["rules"]
    return CVResult(wrong / n, n, int(wrong), k, truth, predicted, t_fit / k, stats, _settings_of(full),
                    fold_settings, conf if all(c is not None for c in conf) else [])


#: row order and labels of the paper's tables
ROW_LABELS = [
    ("tree_nodes", "Number of Tree Nodes"),
    ("taxonomy_nodes", "Number of Taxonomy Nodes"),
    ("taxonomy_leaves", "Number of Taxonomy Leafs"),
    ("taxonomy_interior", "Number of Taxonomy Interior Nodes"),
    ("decisions", "Number of Decisions"),
    ("rules", "Number of Rules"),
    ("decisions_per_rule", "Number of Decisions per Rule"),
    ("error_rate", "Error Rate"),
]


def table(result: CVResult) -> dict:
    """The figures of Tables I/III/V for one evaluated configuration."""
    return {**result.statistics, "error_rate": result.error_rate}


def condis_table(X, y, spec=None, folds: int | None = None, seed: int = 0, auto: bool = False,
                 progress: Callable[[], None] | None = None, **params) -> dict[str, dict]:
    """The four CONDIS variants of Table I (and SKIL R1.2/R5.2 with ``spec``): column name -> figures.

    ``partition`` defaults to the paper's multiway partition; ``auto`` adds the learner that
    chooses its settings in each fold (``CONDIS auto``). ``progress`` is called after each fold
    of each variant."""
    params.setdefault("partition", "multiway")
    from learning.condis import Condis

    cols: dict[str, dict] = {}
    for stop in ("R1.1", "R1.2"):
        for transform in ("R5.1", "R5.2"):
            r = cross_validate(Condis(stop=stop, transform_features=transform, **params), X, y, folds=folds, seed=seed,
                               progress=progress)
            cols[f"CONDIS {stop} {transform}"] = {**table(r), "stop": stop, "transform": transform}
    if auto:
        r = cross_validate(Condis(**{k: v for k, v in params.items() if k != "partition"}), X, y, folds=folds,
                           seed=seed, progress=progress)
        cols["CONDIS auto"] = {**table(r), "settings": r.settings_counts()}
    if spec is not None:
        from learning.skil import Skil

        r = cross_validate(Skil(spec, **{"stop": "R1.2", "transform_features": "R5.2", **params}), X, y,
                           folds=folds, seed=seed, progress=progress)
        cols["SKIL"] = table(r)
    return cols


def format_table(columns: Mapping[str, Mapping]) -> str:
    """Text layout of Table I/III: one row per figure, one column per configuration."""
    names = list(columns)
    width = max(12, *(len(n) for n in names))
    lines = [f"{'':36s}" + "".join(f"{n:>{width + 2}s}" for n in names)]
    for key, label in ROW_LABELS:
        if not any(key in columns[n] for n in names):
            continue
        cells = []
        for n in names:
            v = columns[n].get(key)
            hier = "taxonomy" in key and not n.startswith("SKIL")
            if v is None or hier:
                cells.append("—")
            elif key == "error_rate":
                cells.append(f"{100 * v:.1f}%")
            elif isinstance(v, float):
                cells.append(f"{v:.2f}")
            else:
                cells.append(str(v))
        lines.append(f"{label:36s}" + "".join(f"{c:>{width + 2}s}" for c in cells))
    return "\n".join(lines)


def value_counts(truth: Sequence[Mapping[str, str]], predicted: Sequence[Mapping[str, str]]
                 ) -> dict[tuple[str, str], list[int]]:
    """Per (attribute, value) the examples known to have it: ``[count, wrong]``, sorted."""
    rows: dict[tuple[str, str], list[int]] = {}
    for t, p in zip(truth, predicted):
        for a, v in t.items():
            r = rows.setdefault((a, v), [0, 0])
            r[0] += 1
            r[1] += int(p.get(a) != v)
    return dict(sorted(rows.items()))


def value_errors(result: CVResult) -> list[dict]:
    """Per attribute value: examples that have it and the held-out error rate on them (Fig. 21)."""
    rows = value_counts(result.truth, result.predicted)
    n = result.n_examples
    out = []
    for (a, v), (count, wrong) in sorted(rows.items()):
        # in leave-one-out each held-out example had count-1 others with its value in training
        train = count - 1 if result.folds == n else count * (result.folds - 1) / result.folds
        out.append({"attribute": a, "value": v, "n_examples": count, "n_training": train,
                    "errors": wrong, "error_rate": wrong / count})
    return out


def _axes(size):
    """A figure and its axes, drawn without a display (matplotlib's Agg backend)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=size, dpi=100)


def _save(fig, path) -> Path:
    import matplotlib.pyplot as plt

    fig.tight_layout()
    path = save_figure(fig, path)
    plt.close(fig)
    return path


def plot_value_errors(rows: Sequence[Mapping], path: str | Path, title: str = "") -> Path:
    """Fig. 21 as a PNG: error rate per attribute value against its number of training examples."""
    fig, ax = _axes((6.4, 4.2))
    x = [r["n_training"] for r in rows]
    e = [100 * r["error_rate"] for r in rows]
    ax.scatter(x, e, color="tab:blue")
    for r, xi, ei in zip(rows, x, e):
        ax.annotate(f"{r['attribute']}={r['value']}", (xi, ei), fontsize=7, xytext=(3, 3), textcoords="offset points")
    if len(rows) >= 2 and len(set(x)) >= 2:
        k, b = np.polyfit(np.log(np.maximum(x, 1)), e, 1)
        xs = np.linspace(max(min(x), 1), max(x), 50)
        ax.plot(xs, k * np.log(xs) + b, color="tab:gray", linestyle="--", linewidth=1, label="trend (log fit)")
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel("number of training examples with the value")
    ax.set_ylabel("error rate (%)")
    ax.set_ylim(bottom=0)
    ax.set_title(title or "Error rate per attribute value (cf. paper Fig. 21)")
    return _save(fig, path)


# ------------------------------------------------------------------ risk and coverage

#: the coverages the risk-coverage table reports
COVERAGES = (1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1)


def risk_coverage(result: CVResult, coverages: Sequence[float] = COVERAGES) -> list[dict]:
    """Error against coverage: the share of held-out examples classified to a leaf when the least
    confident are left at the level above (the operator asked), and the error among those classified.

    Examples are ranked by their prediction's confidence (ties keep example order); at coverage
    ``c`` the ``ceil(c·n)`` most confident are classified. Each row gives the coverage, the
    confidence threshold it takes, how many examples are classified and how many of them are wrong.
    """
    if not result.confidence:
        raise ValueError("the learner gives no confidence: no risk-coverage curve")
    conf = np.asarray(result.confidence, dtype=np.float64)
    wrong = np.asarray([any(p.get(a) != v for a, v in t.items()) for t, p in zip(result.truth, result.predicted)])
    order = np.argsort(-conf, kind="stable")
    n = len(conf)
    rows = []
    for c in coverages:
        k = max(1, int(np.ceil(c * n - 1e-9)))
        sel = order[:k]
        errors = int(wrong[sel].sum())
        rows.append({"coverage": k / n, "target_coverage": c, "threshold": float(conf[order[k - 1]]),
                     "n_classified": k, "errors": errors, "error_rate": errors / k})
    return rows


def format_risk_coverage(rows: Sequence[Mapping]) -> str:
    lines = [f"{'coverage':>9s} {'threshold':>10s} {'classified':>11s} {'errors':>7s} {'error':>7s}"]
    for r in rows:
        lines.append(f"{100 * r['coverage']:8.0f}% {r['threshold']:10.3f} {r['n_classified']:11d} "
                     f"{r['errors']:7d} {100 * r['error_rate']:6.1f}%")
    return "\n".join(lines)


def plot_risk_coverage(rows: Sequence[Mapping], path: str | Path, title: str = "") -> Path:
    """The risk-coverage curve as a PNG: error of the classified examples against their share."""
    fig, ax = _axes((6.0, 4.0))
    x = [100 * r["coverage"] for r in rows]
    e = [100 * r["error_rate"] for r in rows]
    ax.plot(x, e, marker="o", color="tab:red")
    full = e[0] if rows and rows[0]["target_coverage"] == 1.0 else None
    if full is not None:
        ax.axhline(full / 2, color="tab:gray", linestyle="--", linewidth=1, label="half the full-coverage error")
        ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("coverage: examples classified to a leaf (%)")
    ax.set_ylabel("error among them (%)")
    ax.set_xlim(0, 102)
    ax.set_ylim(bottom=0)
    ax.set_title(title or "Risk-coverage")
    return _save(fig, path)
