"""One CONDIS tree: the learner the CONDIS kit and SKIL share, and the single-tree classifier.

:class:`CondisTree` is the flat decision-tree learner of :mod:`learning.condis`
without the choice of an ensemble: one tree, grown with the settings given or
chosen by the inner search (:mod:`learning.tune`). :class:`~learning.condis.Condis`
adds that choice; :class:`~learning.ensemble.RuleEnsemble` grows its members as
``CondisTree`` trees. ``_TreeLearner`` holds what CONDIS and SKIL share.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from learning import tune
from learning.tree import Inducer, Node, TRANSFORMS, leaf_paths, route, tree_statistics
from learning.discretize import DEFAULT_SIGNIFICANCE
from learning.errors import NotFittedError
from learning.tune import AUTO

__all__ = ["CondisTree", "Rule"]

log = logging.getLogger(__name__)


@dataclass
class Rule:
    """One learned rule: ``∀x: ∧ F_i(x, [lo, hi[) ⇒ ∧ A_j(x, v_j)`` (a leaf of the tree)."""

    number: int
    conditions: dict[str, tuple[float, float]]
    conclusion: dict[str, str]
    support: int
    error: float
    kind: str
    node_id: int
    attribute_error: dict[str, float]

    @staticmethod
    def _interval(lo: float, hi: float) -> str:
        a = "]-inf" if lo == -np.inf else f"[{lo:.6g}"
        b = "+inf[" if hi == np.inf else f"{hi:.6g}["
        return f"{a}, {b}"

    def __str__(self) -> str:
        lhs = " ∧ ".join(f"{f}(x, {self._interval(*b)})" for f, b in self.conditions.items()) or "true"
        rhs = " ∧ ".join(f"{a}(x, {v})" for a, v in self.conclusion.items())
        return f"∀x: {lhs} ⇒ {rhs}"


def _check_X(X, n_features: int | None = None, name: str = "Condis") -> np.ndarray:
    try:
        X = np.asarray(X)
    except Exception as exc:  # noqa: BLE001 - ragged sequences and the like
        raise ValueError(f"X cannot be read as a 2-d array: {exc}") from None
    if np.iscomplexobj(X):
        raise ValueError("Complex data not supported")
    if X.dtype.kind not in "biuf":
        try:
            X = X.astype(np.float64)
        except TypeError as exc:
            raise TypeError(f"X must be numeric: {exc}") from None
        except ValueError as exc:
            raise ValueError(f"X must be numeric: {exc}") from None
    X = X.astype(np.float64, copy=False)
    if X.ndim != 2:
        raise ValueError(f"Expected 2D array, got {X.ndim}D array instead. Reshape your data "
                         "(X.reshape(-1, 1) for one feature, X.reshape(1, -1) for one sample)")
    if X.shape[0] == 0:
        raise ValueError(f"Found array with 0 sample(s) (shape={X.shape}) while a minimum of 1 is required.")
    if X.shape[1] == 0:
        raise ValueError(f"Found array with 0 feature(s) (shape={X.shape}) while a minimum of 1 is required.")
    if not np.all(np.isfinite(X)):
        raise ValueError("Input X contains NaN or infinity.")
    if n_features is not None and X.shape[1] != n_features:
        raise ValueError(f"X has {X.shape[1]} features, but {name} is expecting {n_features} features as input.")
    return X


class _Params:
    """scikit-learn's parameter protocol over ``_param_names`` (no scikit-learn import needed)."""

    _param_names: tuple[str, ...] = ()

    def get_params(self, deep: bool = True) -> dict:
        return {k: getattr(self, k) for k in self._param_names}

    def set_params(self, **params):
        for k, v in params.items():
            if k not in self._param_names:
                raise ValueError(f"Invalid parameter {k!r} for estimator {type(self).__name__}.")
            setattr(self, k, v)
        return self


class _TreeLearner(_Params):
    """What Condis and Skil share: parameters, validation, the fitted tree, rules, statistics."""

    #: what an ``"auto"`` R5 and R4 try (see :mod:`learning.tune`)
    _auto_transforms: tuple[str, ...] = tune.TRANSFORM_CANDIDATES
    _auto_partitions: tuple[str, ...] = tune.PARTITION_CANDIDATES

    def __repr__(self) -> str:
        defaults = type(self)._defaults()

        def changed(k):
            v, d = getattr(self, k), defaults.get(k)
            if v is d:
                return False
            try:
                return bool(v != d)
            except (TypeError, ValueError):  # arrays (feature_cost) compare element-wise
                return True

        args = ", ".join(f"{k}={getattr(self, k)!r}" for k in self._param_names if changed(k))
        return f"{type(self).__name__}({args})"

    @classmethod
    def _defaults(cls) -> dict:
        import inspect

        return {k: p.default for k, p in inspect.signature(cls.__init__).parameters.items() if k != "self"}

    def __sklearn_tags__(self):
        # Called only by scikit-learn itself (estimator checks, pipelines), so
        # importing it here keeps it an optional dependency of `learning`.
        from sklearn.utils import ClassifierTags, Tags, TargetTags

        tags = Tags(estimator_type="classifier", target_tags=TargetTags(required=True),
                    classifier_tags=ClassifierTags())
        tags.input_tags.allow_nan = False
        return tags

    def _store(self, params: dict) -> None:
        """``__init__``'s parameters kept as given (scikit-learn's rule: no check, no change in ``__init__``)."""
        for k, v in params.items():
            setattr(self, k, v)

    def _check_fitted(self) -> None:
        if not hasattr(self, "tree_"):
            raise NotFittedError(f"This {type(self).__name__} instance is not fitted yet; call fit first.")

    def _validate_common(self, n_features: int):
        if self.stop not in ("R1.1", "R1.2", AUTO) and not callable(self.stop):
            raise ValueError(f"stop must be 'auto', 'R1.1', 'R1.2' or a callable, got {self.stop!r}")
        if (self.transform_features not in TRANSFORMS and self.transform_features != AUTO
                and not callable(self.transform_features)):
            raise ValueError("transform_features must be 'auto', 'R5.1', 'R5.2', 'midpoints' or a callable, "
                             f"got {self.transform_features!r}")
        if self.partition not in ("multiway", "binary", AUTO):
            raise ValueError(f"partition must be 'auto', 'multiway' or 'binary', got {self.partition!r}")
        if isinstance(self.inner_folds, bool) or not isinstance(self.inner_folds, (int, np.integer)) \
                or self.inner_folds < 2:
            raise ValueError(f"inner_folds must be an integer >= 2, got {self.inner_folds!r}")
        if self.select != "entropy" and not callable(self.select):
            raise ValueError(f"select must be 'entropy' or a callable, got {self.select!r}")
        if self.irrelevance not in ("relevance", "literal"):
            raise ValueError(f"irrelevance must be 'relevance' or 'literal', got {self.irrelevance!r}")
        if not 0.0 < float(self.confidence) < 1.0:
            raise ValueError("confidence must lie in ]0, 1[")
        if not 0.0 < float(self.significance) < 1.0:
            raise ValueError("significance must lie in ]0, 1[")
        cost = None
        if self.feature_cost is not None:
            cost = np.asarray(self.feature_cost, dtype=np.float64)
            if cost.shape != (n_features,) or np.any(cost <= 0):
                raise ValueError(f"feature_cost needs {n_features} positive values")
        discrete = np.zeros(n_features, dtype=bool)
        if self.discrete_features is not None:
            discrete[np.asarray(list(self.discrete_features), dtype=np.intp)] = True
        return cost, discrete

    def _grow_tree(self, X, Y, strata, attributes, values, top_level, enabling, hierarchical) -> Node:
        """Choose the settings left ``"auto"`` (inner cross-validation, :mod:`learning.tune`), record
        them as ``stop_``, ``confidence_``, ``transform_features_``, ``partition_`` and ``search_``,
        and grow the tree with them on all of ``X``."""
        cost, discrete = self._validate_common(X.shape[1])

        def make(transform, partition, stop, confidence=float(self.confidence)):
            return Inducer(
                attributes=attributes, values=values, top_level=top_level, enabling=enabling,
                hierarchical=hierarchical, stop=stop, confidence=confidence,
                irrelevance=self.irrelevance, transform=transform, partition=partition,
                select=self.select, cost=cost, discrete=discrete, classify=self.classify,
                significance=float(self.significance), min_split=int(self.min_split), max_depth=self.max_depth,
            )

        auto = AUTO in (self.stop, self.transform_features, self.partition)
        fixed = getattr(self, "_fixed_tree", None)  # set by Condis when a vote answers: no search for the tree
        if fixed is not None:
            stop, conf, transform, partition = fixed
            summary = None
        elif auto and X.shape[0] >= 4:
            choice, summary = tune.search(
                make, X, Y, strata, stop=self.stop, confidence=float(self.confidence), irrelevance=self.irrelevance,
                transform=self.transform_features, partition=self.partition, folds=int(self.inner_folds),
                seed=int(self.random_state), attributes=attributes, values=values,
                transforms=self._auto_transforms, partitions=self._auto_partitions)
            stop, conf, transform, partition = (choice.stop, choice.confidence, choice.transform_features,
                                                choice.partition)
        else:  # nothing to choose (or too few examples to split: the paper's rules)
            stop = "R1.2" if self.stop == AUTO else self.stop
            transform = "R5.2" if self.transform_features == AUTO else self.transform_features
            partition = "binary" if self.partition == AUTO else self.partition
            conf, summary = float(self.confidence), None
        self.stop_, self.confidence_ = stop, conf
        self.transform_features_, self.partition_ = transform, partition
        self.search_ = summary
        inducer = make(transform, partition, stop, conf)
        inducer.feature_sampler = getattr(self, "_feature_sampler", None)  # set by learning.ensemble
        return inducer.fit(X, Y)

    def settings(self) -> dict:
        """The settings the fitted tree was grown with (chosen by the inner search where ``"auto"``)."""
        self._check_fitted()
        out = {"stop": self.stop_, "confidence": self.confidence_, "transform_features": self.transform_features_,
               "partition": self.partition_}
        if self.search_ is not None:
            out["chosen_by"] = (f"{self.search_['inner_folds']}-fold inner cross-validation "
                                f"({self.search_['chosen_errors']}/{self.search_['n_examples']} errors)")
        return out

    def settings_text(self) -> str:
        """The fitted settings in one line, e.g. ``R1.2 (confidence 0.975), R5.2, binary``."""
        s = self.settings()
        stop = s["stop"] if not callable(s["stop"]) else getattr(s["stop"], "__name__", "custom stop")
        if stop == "R1.2":
            stop += f" (confidence {s['confidence']:g})"
        tr = s["transform_features"]
        tr = tr if isinstance(tr, str) else getattr(tr, "__name__", "custom R5")
        text = f"{stop}, {tr}, {s['partition']}"
        if "chosen_by" in s:
            text += f"; chosen by {s['chosen_by']}"
        return text

    def _prepare(self, X) -> np.ndarray:
        if self.init is not None:
            X = self.init(X)
        return X

    # -- reading the model
    def _feature_names(self) -> list[str]:
        names = getattr(self, "feature_names_in_", None)
        if names is None:
            return [f"x{i}" for i in range(self.n_features_in_)]
        return list(names)

    def rules(self, feature_names: Sequence[str] | None = None) -> list[Rule]:
        """The leaves of the tree as rules, in tree order (rule numbers 1..n)."""
        self._check_fitted()
        names = list(feature_names) if feature_names is not None else self._feature_names()
        out = []
        for k, (leaf, conds) in enumerate(leaf_paths(self.tree_, names), 1):
            out.append(Rule(k, conds, self._conclusion(leaf), leaf.n, leaf.error, leaf.kind, leaf.id,
                            self._attribute_error(leaf)))
        return out

    @staticmethod
    def _attribute_error(leaf: Node) -> dict[str, float]:
        out = {}
        for a, v in leaf.description.items():
            counts = leaf.counts.get(a, {})
            tot = sum(counts.values())
            out[a] = 0.0 if tot == 0 else 1.0 - counts.get(v, 0) / tot
        return out

    def statistics(self) -> dict:
        """Tree nodes, decisions, rules, decisions per rule (and taxonomy figures): Tables I, III, V."""
        self._check_fitted()
        return tree_statistics(self.tree_)

    def export_text(self, feature_names: Sequence[str] | None = None) -> str:
        """The rules, one a line, as ``∀x: ... ⇒ ...`` with support and training error."""
        return "\n".join(f"{r.number:3d}. {r}   [support {r.support}, error {r.error:.2f}]"
                         for r in self.rules(feature_names))

    def score(self, X, y) -> float:
        """Mean accuracy of :meth:`predict` on ``X`` against ``y``."""
        return float(np.mean(self.predict(X) == np.asarray(y)))


class CondisTree(_TreeLearner):
    """Flat decision-tree learner with the pluggable rules R1–R6 (see :mod:`learning.condis`): one tree.

    Learned attributes: ``tree_`` (the root :class:`~learning.Node`),
    ``classes_``, ``n_features_in_``, ``feature_names_in_`` (when
    ``feature_names`` is given or ``X`` is a DataFrame).
    """

    # measured on 36 simulated development problems (10-fold, 4,060 examples): choosing among
    # midpoints and R5.1 with binary cuts made 835 errors against 838 for every R5 and R4, in
    # under half the time; the multiway trees were the worst of all (957-993 at R5.1).
    # Midpoints first: a tie goes to the cut halfway between two examples, as a CART tree cuts
    _auto_transforms = ("midpoints", "R5.1")
    _auto_partitions = ("binary",)

    _param_names = ("stop", "transform_features", "partition", "select", "confidence", "irrelevance", "significance",
                    "feature_cost", "discrete_features", "classify", "init", "min_split", "max_depth",
                    "feature_names", "attribute", "inner_folds", "random_state")

    def __init__(self, stop: str | Callable = AUTO, transform_features: str | Callable = AUTO,
                 partition: str = AUTO, select: str | Callable = "entropy", confidence: float = 0.975,
                 irrelevance: str = "relevance", significance: float = DEFAULT_SIGNIFICANCE, feature_cost=None,
                 discrete_features=None, classify: Callable | None = None, init: Callable | None = None,
                 min_split: int = 2, max_depth: int | None = None, feature_names=None, attribute: str = "class",
                 inner_folds: int = 4, random_state: int = 0):
        self._store({k: v for k, v in locals().items() if k != "self"})

    def fit(self, X, y):
        """Grow the tree on ``X`` (n, f) and class labels ``y`` (n,). Returns self."""
        columns = getattr(X, "columns", None)
        if y is None:
            raise ValueError("Condis requires y to be passed, but the target y is None")
        X = _check_X(self._prepare(X))
        y = np.asarray(y)
        if y.ndim == 2 and y.shape[1] == 1:
            y = y.ravel()
        if y.ndim != 1 or len(y) != X.shape[0]:
            raise ValueError(f"y must have shape ({X.shape[0]},), got {y.shape}")
        if y.dtype.kind == "f":
            if not np.all(np.isfinite(y)):
                raise ValueError("Input y contains NaN or infinity.")
            if np.any(y != np.round(y)):
                raise ValueError("Unknown label type: continuous targets; Condis is a classifier.")
        classes, codes = np.unique(y, return_inverse=True)
        codes = codes.reshape(-1)
        self.tree_ = self._grow_tree(X, codes.reshape(-1, 1).astype(np.int64), codes, [self.attribute],
                                     [[str(c) for c in classes]], [0], {}, False)
        self.classes_ = classes
        self.n_features_in_ = X.shape[1]
        names = self.feature_names if self.feature_names is not None else columns
        if names is not None:
            self.feature_names_in_ = np.asarray([str(n) for n in names], dtype=object)
        # a leaf's class: the first class whose text is the leaf's label, else the first class
        index_of: dict[str, int] = {}
        for i, c in enumerate(classes.tolist()):
            index_of.setdefault(str(c), i)
        self._leaf_class = {n.id: index_of.get(n.description.get(self.attribute), 0)
                            for n in self.tree_.walk() if n.is_leaf}
        if log.isEnabledFor(logging.DEBUG):
            log.debug("Condis fitted: %s", self.statistics())
        return self

    def _class_of(self, leaf):
        label = leaf.description.get(self.attribute)
        for c in self.classes_:
            if str(c) == label:
                return c
        return self.classes_[0]

    def _conclusion(self, leaf) -> dict[str, str]:
        return dict(leaf.description)

    def apply(self, X) -> np.ndarray:
        """The id of the leaf each row of ``X`` reaches."""
        self._check_fitted()
        X = _check_X(self._prepare(X), self.n_features_in_, type(self).__name__)
        return route(self.tree_, X)

    def predict(self, X) -> np.ndarray:
        """Class of each row of ``X``."""
        leaves = self.apply(X)
        lut = np.zeros(max(self._leaf_class) + 1, dtype=np.intp)
        for k, v in self._leaf_class.items():
            lut[k] = v
        return self.classes_[lut[leaves]]

    def prediction_confidence(self, X) -> np.ndarray:
        """How far each prediction can be trusted: the Laplace estimate ``(c + 1) / (n + 2)`` of the
        accuracy of the leaf reached (``n`` its training examples, ``c`` those of its class)."""
        leaves = self.apply(X)
        nodes = {n.id: n for n in self.tree_.walk()}
        out = np.empty(len(leaves))
        for i, lid in enumerate(leaves.tolist()):
            node = nodes[lid]
            counts = node.counts.get(self.attribute, {})
            n = sum(counts.values())
            out[i] = (counts.get(node.description.get(self.attribute), 0) + 1.0) / (n + 2.0)
        return out

    def predict_proba(self, X) -> np.ndarray:
        """Class frequencies at the leaf each row reaches (the parent's for an empty leaf)."""
        leaves = self.apply(X)
        nodes = {n.id: n for n in self.tree_.walk()}
        k = len(self.classes_)
        table = {}
        for lid in set(leaves.tolist()):
            counts = nodes[lid].counts.get(self.attribute, {})
            row = np.array([counts.get(str(c), 0) for c in self.classes_], dtype=np.float64)
            if row.sum() == 0:
                row[self.classes_.tolist().index(self._class_of(nodes[lid]))] = 1.0
            table[lid] = row / row.sum()
        return np.stack([table[lid] for lid in leaves.tolist()]) if len(leaves) else np.empty((0, k))
