"""The fast path of tree growth: one flat class, binary cuts at the midpoints between values.

The trees of a vote (and the one tree grown beside it) are flat CONDIS trees with
binary tests at midpoint cuts (R1.1 or R1.2). :func:`grow_flat_midpoints` grows
them node for node as :class:`~learning.tree.growth.Inducer` does (the same
tests, counts, descriptions, p-values and node ids, depth first), with far
fewer numpy calls a node: the candidate features' values are sorted once at the
node and the class counts on each side of every cut read from running sums,
instead of making the cut matrix, coding every value against it and counting
the contingency tables. The gains are computed with the same floating-point
steps (:func:`~learning.tree.gain._binary_gain`'s), so the same test wins, ties
included (the first feature, then the lowest cut).
"""
from __future__ import annotations

import numpy as np
from scipy.special import chdtrc

from learning.discretize.blind import MAX_MIDPOINTS
from learning.tree.gain import _plogp_sum, _xlogx
from learning.tree.node import LEAF, TEST, Node
from learning.tree.stop import independence_p_value


def fits(inducer, X: np.ndarray, Y: np.ndarray) -> bool:
    """Whether the fast path grows the tree ``inducer`` would: one attribute, all labels known,
    midpoint cuts, binary tests, R1.1 or R1.2, entropy, no costs, discrete features or user rules."""
    return (len(inducer.attributes) == 1 and not inducer.enabling and not inducer.hierarchical
            and inducer.transform_rule is None and inducer.transform_name == "midpoints"
            and inducer.partition == "binary" and inducer.stop in ("R1.1", "R1.2")
            and inducer.select == "entropy" and inducer.cost is None and not inducer.discrete.any()
            and inducer.classify is None and list(inducer.top_level) == [0]
            and 0 < X.shape[0] <= MAX_MIDPOINTS + 1 and Y.shape[1] == 1 and bool((Y[:, 0] >= 0).all()))


def two_row_p_value(table: np.ndarray) -> float:
    """:func:`~learning.tree.stop.independence_p_value` of a table of two rows (a binary test), the
    same float: the same steps in Python floats, where numpy adds the few terms one after the
    other (fewer than 8; from 8 on numpy sums pairwise, and the numpy function is called)."""
    top, bottom = table.tolist()
    keep = [j for j in range(len(top)) if top[j] + bottom[j] > 0]
    if len(keep) < 2 or not any(top) or not any(bottom):
        return 1.0
    if 2 * len(keep) >= 8:
        return independence_p_value(table)
    rows = (sum(top[j] for j in keep), sum(bottom[j] for j in keep))
    cols = [top[j] + bottom[j] for j in keep]
    n = float(sum(rows))
    stat = 0.0
    for r, row in zip(rows, (top, bottom)):
        for c, j in zip(cols, keep):
            e = r * c / n
            d = row[j] - e
            stat += d * d / e
    return float(chdtrc(len(keep) - 1, stat))


class _FlatGrower:
    """Grows the tree of one :class:`Inducer` on the fast path (see :func:`fits`)."""

    def __init__(self, inducer, X: np.ndarray, Y: np.ndarray):
        self.X, self.y = X, np.ascontiguousarray(Y[:, 0])
        self.XT = np.ascontiguousarray(X.T)
        self.small = bool(np.abs(X).max() < 1e307)  # no midpoint of two values overflows
        self.rows: dict[int, np.ndarray] = {}
        self.ranks = np.arange(1, X.shape[0] + 1, dtype=np.float64)
        self.attr = inducer.attributes[0]
        self.names = inducer.values[0]
        self.C = len(self.names)
        self.eye = np.eye(self.C)
        self.sampler = inducer.feature_sampler
        self.all_feats = np.arange(X.shape[1])
        self.min_split, self.max_depth = inducer.min_split, inducer.max_depth
        if inducer.stop == "R1.2":
            c = inducer.confidence
            self.threshold = (1.0 - c) if inducer.irrelevance == "relevance" else c
        else:
            self.threshold = None
        self.next_id = 0

    def node(self, kind: str, n: int, depth: int, counts: list[int], label: int, closed: bool) -> Node:
        """A node as Inducer._node makes it for one attribute (``closed``: every example has ``label``)."""
        node = Node(self.next_id, kind, n, depth)
        self.next_id += 1
        if closed:
            node.closed = {self.attr: self.names[label]}
        node.description = {self.attr: self.names[label]}
        node.counts[self.attr] = {self.names[i]: c for i, c in enumerate(counts) if c}
        node.error = 0 / n if closed else (sum(counts) - counts[label]) / n
        return node

    def grow(self, idx: np.ndarray, depth: int, parent_label: int | None) -> Node:
        n = len(idx)
        yn = self.y[idx]
        counts = np.bincount(yn, minlength=self.C).tolist()
        closed = n in counts
        if closed:
            label = counts.index(n)
        else:  # R2: the majority, ties to the parent's (max keeps the first of equal values, as argmax)
            c = [float(v) for v in counts]
            if parent_label is not None:
                c[parent_label] += 0.5
            label = max(range(self.C), key=c.__getitem__)
        feats = self.all_feats
        if self.sampler is not None:  # drawn at every node, as Inducer draws (the generator's order)
            drawn = self.sampler(feats)
        if closed or n < self.min_split or (self.max_depth is not None and depth >= self.max_depth):
            return self.node(LEAF, n, depth, counts, label, closed)
        if self.sampler is not None:
            feats = np.sort(np.asarray(drawn, dtype=np.intp))
        best = self.best_test(idx, yn, feats, counts)
        if best is None or best[1] <= 1e-12:
            return self.node(LEAF, n, depth, counts, label, False)
        j, gain, cut, table = best
        p = two_row_p_value(table)
        if self.threshold is not None and p > self.threshold:
            return self.node(LEAF, n, depth, counts, label, False)
        node = self.node(TEST, n, depth, counts, label, False)
        node.feature, node.attribute, node.cuts = j, self.attr, np.array([cut])
        node.p_value, node.gain = p, gain
        left = self.X[idx, j] < cut
        node.children.append(self.grow(idx[left], depth + 1, label))
        node.children.append(self.grow(idx[~left], depth + 1, label))
        return node

    def best_test(self, idx: np.ndarray, yn: np.ndarray, feats: np.ndarray, counts: list[int]):
        """``(feature, gain, cut, table)`` of the best binary midpoint test, or None (no cut)."""
        n, F, C = len(idx), len(feats), self.C
        V = self.XT[feats][:, idx]  # (F, n)
        order = V.argsort(axis=1, kind="stable")
        rows = self.rows.get(F)
        if rows is None:
            rows = self.rows[F] = np.arange(F)[:, None]
        Vs = V[rows, order]  # each row sorted
        lower, upper = Vs[:, :-1], Vs[:, 1:]
        valid = upper != lower  # (F, n-1): a cut between positions i and i+1
        if not valid.any():
            return None
        m = n - 1
        mid = (upper + lower) / 2.0
        parts = np.empty((3, F, m, C))
        np.cumsum(self.eye[yn[order[:, :m]]], axis=1, out=parts[0])  # class counts of the i + 1 lowest
        ns = np.empty((3, F, m))
        ns[0] = self.ranks[:m]
        onto = valid & (mid == lower)
        if onto.any():
            # a midpoint of two neighbouring floats rounded onto the lower one: below that cut lie
            # only the values under the lower one (what comparing with the cut gives)
            for f, i in zip(*np.nonzero(onto)):
                r = int(np.searchsorted(Vs[f], mid[f, i], side="left"))
                parts[0, f, i] = parts[0, f, r - 1] if r else 0.0
                ns[0, f, i] = r
        if not self.small:
            valid &= np.isfinite(mid)  # past the largest float: no cut
        parts[2] = np.array(counts, dtype=np.float64)
        np.subtract(parts[2], parts[0], out=parts[1])
        # the steps of _binary_gain: n * entropy of each part (the counts are whole numbers, so
        # their sums are exact however they are made), the node's gain at each cut
        ns[2] = n
        np.subtract(n, ns[0], out=ns[1])
        h = _xlogx(ns) - _plogp_sum(parts)
        gain = (h[2] - h[0] - h[1]) / n
        valid &= ns[0] > 0
        gain[~valid] = -np.inf
        flat = int(gain.argmax())
        fi, ki = divmod(flat, m)
        if not valid[fi, ki]:
            return None
        return int(feats[fi]), float(gain[fi, ki]), mid[fi, ki], parts[:2, fi, ki].copy()


def grow_flat_midpoints(inducer, X: np.ndarray, Y: np.ndarray) -> Node:
    """The tree ``inducer.fit(X, Y)`` grows, on the fast path (check :func:`fits` first)."""
    return _FlatGrower(inducer, X, Y).grow(np.arange(X.shape[0]), 0, None)
