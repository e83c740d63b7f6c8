"""Settings chosen inside ``fit``: an inner cross-validation on the training examples only.

A learner whose ``stop``, ``transform_features`` or ``partition`` is
``"auto"`` (the default) chooses them on each training set it is given. The
candidates are every combination of

- R5 (``transform_features``): ``"R5.2"`` (the paper's class intervals),
  ``"R5.1"`` (equal width) and ``"midpoints"`` (every midpoint between two
  successive values, binary partition only);
- R4 (``partition``): ``"binary"`` and ``"multiway"``;
- R1 (``stop``): ``"R1.1"`` and ``"R1.2"`` at the confidences of
  :data:`CONFIDENCES`.

The examples are split into ``inner_folds`` stratified folds (seeded by
``random_state``); for each fold and each (R5, R4) pair one R1.1 tree is grown
on the other folds. A R1.2 tree at confidence ``c`` is that tree stopped at
every node whose chi-square p-value exceeds ``1 − c`` (R1.2 decides at each
node from the node's own examples, and the node's description is made before
the decision), so every stop rule is scored from the same trees without
growing them again. The candidate with the fewest held-out errors wins; ties
go to the earlier candidate in :func:`candidates` order (the paper's
R5.2/binary first, and at equal R5/R4 the higher confidence, the smaller tree).

Nothing outside the training examples is looked at: a leave-one-out or k-fold
run of a learner with ``"auto"`` settings is a nested cross-validation.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learning.tree import Node, route

__all__ = ["AUTO", "CONFIDENCES", "Choice", "candidates", "inner_fold_ids", "search"]

AUTO = "auto"
#: confidences of R1.2 the search tries (the paper's 97.5 % among them)
CONFIDENCES = (0.999, 0.99, 0.975, 0.95, 0.9)
TRANSFORM_CANDIDATES = ("R5.2", "R5.1", "midpoints")
PARTITION_CANDIDATES = ("binary", "multiway")


@dataclass(frozen=True)
class Choice:
    """One candidate setting: R1 (stop, confidence), R5, R4."""

    stop: str
    confidence: float
    transform_features: str
    partition: str

    def as_dict(self) -> dict:
        return {"stop": self.stop, "confidence": self.confidence, "transform_features": self.transform_features,
                "partition": self.partition}

    def __str__(self) -> str:
        r1 = self.stop if self.stop == "R1.1" else f"R1.2@{self.confidence:g}"
        return f"{r1} {self.transform_features} {self.partition}"


def candidates(stop, confidence: float, transform, partition, transforms=TRANSFORM_CANDIDATES,
               partitions=PARTITION_CANDIDATES) -> list[tuple[str, str, list[tuple[str, float]]]]:
    """The (R5, R4, [(stop, confidence), ...]) groups to score; one tree per group and fold.
    ``transforms`` and ``partitions`` are what an ``"auto"`` R5 and R4 try."""
    transforms = tuple(transforms) if transform == AUTO else (transform,)
    partitions = tuple(partitions) if partition == AUTO else (partition,)
    if stop == AUTO:
        stops = [("R1.2", c) for c in CONFIDENCES] + [("R1.1", 1.0)]
    else:
        stops = [(stop, float(confidence))]
    out = []
    for t in transforms:
        for p in partitions:
            if t == "midpoints" and p == "multiway" and AUTO in (transform, partition):
                continue  # one branch per distinct value: not a partition a rule can use
            # every midpoint as a cut grows R1.1 trees down to single examples: the search
            # leaves R1.1 out there (measured: chosen in 1 of 90 simulated training sets, and
            # the largest trees of the search)
            group = [sc for sc in stops if not (t == "midpoints" and stop == AUTO and sc[0] == "R1.1")]
            out.append((t, p, group))
    return out


def inner_fold_ids(labels: np.ndarray, folds: int, seed: int) -> np.ndarray:
    """Stratified fold of each example: each class dealt round-robin over the folds in a seeded order."""
    n = len(labels)
    rng = np.random.default_rng(seed)
    ids = np.empty(n, dtype=np.intp)
    start = 0
    for c in np.unique(labels):
        members = np.nonzero(labels == c)[0]
        members = members[rng.permutation(len(members))]
        ids[members] = (start + np.arange(len(members))) % folds
        start += len(members)
    return ids


def _threshold(stop: str, confidence: float, irrelevance: str) -> float:
    """The p-value above which a R1.2 node stops (``inf``: R1.1 never stops on the test)."""
    if stop == "R1.1" or callable(stop):
        return np.inf
    return 1.0 - confidence if irrelevance == "relevance" else confidence


def _stop_nodes(root: Node, thresholds: list[float]) -> dict[int, list[Node]]:
    """For each leaf id: the node where an example reaching it stops, one per threshold."""
    out: dict[int, list[Node]] = {}

    def rec(node, ancestors):
        if node.is_leaf:
            stops = []
            for t in thresholds:
                chosen = node
                for a in ancestors:
                    if a.p_value is not None and a.p_value > t:
                        chosen = a
                        break
                stops.append(chosen)
            out[node.id] = stops
            return
        ancestors = ancestors + [node]
        for c in node.children:
            rec(c, ancestors)

    rec(root, [])
    return out


def _desc_codes(node: Node, attributes, values) -> np.ndarray:
    codes = np.full(len(attributes), -1, dtype=np.int64)
    for i, a in enumerate(attributes):
        v = node.description.get(a)
        if v is not None:
            codes[i] = values[i].index(v)
    return codes


def search(make_inducer, X: np.ndarray, Y: np.ndarray, strata: np.ndarray, *, stop, confidence: float,
           irrelevance: str, transform, partition, folds: int, seed: int,
           attributes, values, transforms=TRANSFORM_CANDIDATES,
           partitions=PARTITION_CANDIDATES) -> tuple[Choice, dict]:
    """Score every candidate by ``folds``-fold cross-validation on ``X``, ``Y`` (value codes, -1 unknown).

    ``make_inducer(transform, partition, stop, confidence)`` returns an :class:`~learning.Inducer`;
    ``strata`` is one label per example for the stratified folds. An example is an
    error when a known value of it differs from the prediction (as in Table III).
    ``transforms`` and ``partitions`` are the R5 and R4 an ``"auto"`` one tries.
    Returns the chosen :class:`Choice` and a summary (candidates and their errors).
    """
    n = X.shape[0]
    groups = candidates(stop, confidence, transform, partition, transforms, partitions)
    ids = inner_fold_ids(strata, max(2, min(folds, n)), seed)
    k = int(ids.max()) + 1
    errors: dict[Choice, int] = {}
    for t, p, stops in groups:
        thresholds = [_threshold(s, c, irrelevance) for s, c in stops]
        # one tree per fold, grown with the loosest stop of the group and cut back for the others
        if callable(stop):
            grow = (stop, confidence)
        elif all(s == "R1.2" for s, _ in stops):
            grow = stops[int(np.argmax(thresholds))]
        else:
            grow = ("R1.1", confidence)
        wrong = np.zeros(len(stops), dtype=np.int64)
        for f in range(k):
            test = np.nonzero(ids == f)[0]
            train = np.nonzero(ids != f)[0]
            if len(test) == 0 or len(train) == 0:
                continue
            root = make_inducer(t, p, *grow).fit(X[train], Y[train])
            leaves = route(root, X[test])
            table = _stop_nodes(root, thresholds)
            codes_of: dict[int, np.ndarray] = {}
            Yt = Y[test]
            known = Yt >= 0
            for j in range(len(thresholds)):
                pred = np.empty_like(Yt)
                for r, leaf in enumerate(leaves.tolist()):
                    node = table[leaf][j]
                    got = codes_of.get(node.id)
                    if got is None:
                        got = codes_of[node.id] = _desc_codes(node, attributes, values)
                    pred[r] = got
                wrong[j] += int(np.count_nonzero((known & (pred != Yt)).any(axis=1)))
        for (s, c), w in zip(stops, wrong.tolist()):
            errors[Choice(s, c, t, p)] = w
    best = min(errors, key=lambda ch: errors[ch])  # first minimum: candidates() order breaks ties
    summary = {"inner_folds": k, "n_examples": n, "errors": {str(ch): w for ch, w in errors.items()},
               "chosen": str(best), "chosen_errors": errors[best]}
    return best, summary

