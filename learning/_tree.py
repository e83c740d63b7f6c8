"""The induction engine shared by CONDIS and SKIL (private; use :mod:`learning.condis`, :mod:`learning.skil`).

One recursive procedure, Fig. 14 of the paper: at each node find the
attributes that can be closed (one value in all examples) and open the ones
their values enable; stop (R1) or transform the features (R5) for each open
attribute, select the (attribute, feature) pair of highest information gain
(R3), test its irrelevance with the chi-square test of independence (R1.2),
partition the examples (R4) and recurse. CONDIS is the case of one
attribute (the flat class) and no enabling triples; its nodes are TEST and
LEAF only.

The hot path is numpy over the examples of a node; Python loops run over
features and attributes, never over examples. With the built-in R5.2 and no
user rule, the tree is grown level by level and the R5.2 cuts of a level's
nodes are made in few calls (the arrays of one node are small, so a call
costs about what a node costs); the tree, ids included, is the one
depth-first growth gives.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np
from scipy.special import chdtrc

from learning.discretize import (_unit_cut_matrices, class_interval_cut_matrix, class_interval_cuts,
                                 equal_width_cut_matrix, equal_width_cuts, midpoint_cut_matrix, midpoint_cuts,
                                 pad_cuts)

TEST, LEAF, H_NODE, H_LEAF = "TEST", "LEAF", "H_NODE", "H_LEAF"
#: children's cut matrices are made in one call up to this many examples in all; above it
#: the work is in the rows, and one call per child saves the copies of concatenating them
#: (measured on 30,000 synthetic examples: 5% faster fits than batching every split)
_BATCH_ROWS = 4096

TRANSFORMS: dict[str, Callable] = {"R5.1": equal_width_cuts, "R5.2": class_interval_cuts,
                                   "midpoints": midpoint_cuts}
#: the same rules, returning padded cut matrices (the fast path)
_MATRIX = {"R5.1": equal_width_cut_matrix, "R5.2": class_interval_cut_matrix}


@dataclass
class Node:
    """A node of a learned tree.

    ``cuts`` and ``children``: child ``k`` takes the examples whose value of
    ``feature`` lies in ``[cuts[k-1], cuts[k][`` (open-ended at both ends).
    ``closed`` holds the attribute values this node determines (a concept of
    the hierarchy when not empty, SKIL only); ``description`` the complete
    attribute values predicted for an example reaching this node.
    """

    id: int
    kind: str
    n: int
    depth: int
    closed: dict[str, str] = field(default_factory=dict)
    description: dict[str, str] = field(default_factory=dict)
    counts: dict[str, dict[str, int]] = field(default_factory=dict)
    error: float = 0.0
    feature: int | None = None
    attribute: str | None = None
    cuts: np.ndarray | None = None
    children: list["Node"] = field(default_factory=list)
    p_value: float | None = None
    gain: float | None = None

    @property
    def is_leaf(self) -> bool:
        return not self.children

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()


def entropy_rows(table: np.ndarray) -> np.ndarray:
    """Entropy (bits) of each row of a count table."""
    tot = table.sum(axis=-1, keepdims=True)
    p = np.divide(table, tot, out=np.zeros_like(table, dtype=np.float64), where=tot > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = -np.where(p > 0, p * np.log2(p), 0.0).sum(axis=-1)
    return h


def info_gain(table: np.ndarray) -> float:
    """ID3 information gain of a (values × classes) contingency table."""
    n = table.sum()
    if n == 0:
        return 0.0
    base = entropy_rows(table.sum(axis=0))
    rows = table.sum(axis=1)
    return float(base - np.dot(rows / n, entropy_rows(table)))


def independence_p_value(table: np.ndarray) -> float:
    """p-value of the chi-square test of independence of a contingency table (1.0 if degenerate)."""
    rows, cols = table.sum(axis=1), table.sum(axis=0)
    keep_r, keep_c = rows > 0, cols > 0
    if keep_r.all() and keep_c.all():  # the usual case: no copy, the same sums
        t = table
    else:
        t = table[keep_r][:, keep_c]
        rows, cols = t.sum(axis=1), t.sum(axis=0)
    if t.shape[0] < 2 or t.shape[1] < 2:
        return 1.0
    n = t.sum()
    expected = rows[:, None] * cols[None, :] / n
    stat = float(((t - expected) ** 2 / expected).sum())
    dof = (t.shape[0] - 1) * (t.shape[1] - 1)
    return float(chdtrc(dof, stat))


def _codes(Xa: np.ndarray, cuts: np.ndarray, many: bool = False) -> np.ndarray:
    """Qualitative value index of each value: (n, F) from X (n, F) and padded cuts (F, K).

    ``many``: the cuts are about as many as the values (midpoints): one binary search per
    feature is then cheaper than comparing every value with every cut."""
    n, F = Xa.shape
    K = cuts.shape[1]
    if K == 0:
        return np.zeros((n, F), dtype=np.int64)
    if many:
        out = np.empty((F, n), dtype=np.int64)
        for j in range(F):
            out[j] = np.searchsorted(cuts[j], Xa[:, j], side="right")
        return out.T
    # feature-major (F, n) rows, contiguous: column-major Xa is that already (the inducer's
    # gathers give it), a row-major one is copied once (else the comparisons below run
    # strided, 4 to 14 times slower)
    cols = Xa.T if Xa.flags.f_contiguous else np.ascontiguousarray(Xa.T)
    if n * F * K <= 4_000_000 and K < 255:
        # one comparison per cut, summed over the cuts as bytes: summing bools over a short
        # last axis (n, F, K) casts every element and costs five times more
        return np.add.reduce((cols[None, :, :] >= cuts.T[:, :, None]).view(np.uint8), axis=0, dtype=np.uint8).T
    # big nodes: per-feature binary search, memory stays O(n)
    out = np.empty((F, n), dtype=np.int64)
    for j in range(F):
        out[j] = np.searchsorted(cuts[j], cols[j], side="right")
    return out.T


def _tables(codes: np.ndarray, y: np.ndarray, K: int, C: int) -> np.ndarray:
    """Contingency tables of every feature: (F, K+1, C)."""
    n, F = codes.shape
    flat = (np.arange(F)[None, :] * (K + 1) + codes) * C + y[:, None]
    return np.bincount(flat.ravel(), minlength=F * (K + 1) * C).reshape(F, K + 1, C).astype(np.float64)


def _plogp_sum(t: np.ndarray) -> np.ndarray:
    """Σ c log2 c over the last axis (for entropies from counts)."""
    # log2 only where c > 0 (0 elsewhere): the same values as a masked where(), fewer temporaries
    out = np.zeros(t.shape)
    np.log2(t, out=out, where=t > 0)
    out *= t
    return out.sum(axis=-1)


def _xlogx(n: np.ndarray) -> np.ndarray:
    out = np.zeros(n.shape)
    np.log2(n, out=out, where=n > 0)
    out *= n
    return out


def _entropy_n(t: np.ndarray, n: np.ndarray | None = None) -> np.ndarray:
    """n · H(t) over the last axis: n log2 n − Σ c log2 c (``n``: the row sums, when known)."""
    if n is None:
        n = t.sum(axis=-1)
    return _xlogx(n) - _plogp_sum(t)


def _multiway_gain(tables: np.ndarray, valid_k: np.ndarray) -> np.ndarray:
    """ID3 gain of each feature's multiway split (F,); -inf where the feature has no cut."""
    total = tables.sum(axis=1)  # (F, C)
    n = total.sum(axis=1)
    base = _entropy_n(total)
    cond = _entropy_n(tables).sum(axis=1)
    gain = np.where(n > 0, (base - cond) / np.where(n > 0, n, 1.0), 0.0)
    return np.where(valid_k > 0, gain, -np.inf)


def _binary_gain(tables: np.ndarray, cuts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gain of a binary split at each cut (F, K); -inf for padding or a cut that leaves a side empty.

    Also returns the two sides' class counts (2, F, K, C): ``[0]`` the values
    below each cut, ``[1]`` the others (the split's contingency table).
    """
    F, K1, C = tables.shape
    # left side, right side and the whole node in one array, so each entropy step is one
    # numpy call for the three (the node's entropy is the same in every cut's row); the
    # counts are whole numbers, exact in any order of summation
    parts = np.empty((3, F, K1 - 1, C))
    np.cumsum(tables[:, :-1, :], axis=1, out=parts[0])  # values < cuts[k]
    parts[2] = parts[0, :, -1:, :] + tables[:, -1:, :]  # all values
    np.subtract(parts[2], parts[0], out=parts[1])
    ns = parts.sum(axis=3)  # (3, F, K)
    h = _xlogx(ns) - _plogp_sum(parts)  # n * entropy of each part
    n = ns[2]
    gain = (h[2] - h[0] - h[1]) / np.where(n > 0, n, 1.0)
    # a padding cut (+inf) leaves the right side empty: the side test rules it out too
    ok = (ns[0] > 0) & (ns[1] > 0)
    return np.where(ok, gain, -np.inf), parts[:2]


class Inducer:
    """Grows one tree; see the module docstring. All arguments are already validated."""

    def __init__(self, *, attributes: Sequence[str], values: Sequence[Sequence[str]], top_level: Sequence[int],
                 enabling: dict[tuple[int, int], list[int]], hierarchical: bool, stop: str | Callable,
                 confidence: float, irrelevance: str, transform: str | Callable, partition: str,
                 select: str | Callable, cost: np.ndarray | None, discrete: np.ndarray,
                 classify: Callable | None, significance: float, min_split: int, max_depth: int | None) -> None:
        self.attributes = list(attributes)
        self.values = [list(v) for v in values]
        self.top_level = list(top_level)
        self.enabling = enabling
        self.hierarchical = hierarchical
        self.stop = stop
        self.confidence = confidence
        self.irrelevance = irrelevance
        self.transform_rule = transform if callable(transform) else None
        self.transform_name = transform if isinstance(transform, str) else getattr(transform, "__name__", "custom")
        self.significance = significance
        self.partition = partition
        self.select = select
        self.cost = cost
        self.discrete = discrete
        self.classify = classify
        self.min_split = min_split
        self.max_depth = max_depth
        #: None, or a callable ``features -> subset`` drawn at every node (random-subspace ensembles)
        self.feature_sampler: Callable | None = None

    # -- R5 for one attribute
    def _cut_matrix(self, X: np.ndarray, y: np.ndarray, n_classes: int, feats: np.ndarray) -> np.ndarray:
        """Padded cuts (len(feats), K) for the classes ``y``; ``X`` holds the columns ``feats``."""
        cont = ~self.discrete[feats]
        parts: list[np.ndarray] = []
        if cont.any():
            # all continuous (force/torque features): the built-in rules read X as it is and
            # their matrix is returned as it is, no copies; a user's rule gets its own copy
            Xc = X if cont.all() else X[:, cont]
            if self.transform_rule is not None:
                m = pad_cuts(list(self.transform_rule(X[:, cont], y, n_classes)))
            elif self.transform_name == "R5.2":
                m = class_interval_cut_matrix(Xc, y, n_classes, self.significance)
            elif self.transform_name == "midpoints":
                m = midpoint_cut_matrix(Xc)
            else:
                m = equal_width_cut_matrix(Xc)
            if cont.all():
                return m
            parts.append((cont, m))
        if (~cont).any():
            parts.append((~cont, pad_cuts([self.discrete_cuts[j] for j in feats[~cont].tolist()])))
        K = max((m.shape[1] for _, m in parts), default=0)
        out = np.full((len(feats), K), np.inf)
        for mask, m in parts:
            out[np.nonzero(mask)[0], : m.shape[1]] = m
        return out

    def fit(self, X: np.ndarray, Y: np.ndarray) -> Node:
        self.X, self.Y = X, Y
        self._next_id = 0
        sizes = [len(v) for v in self.values]
        self._offsets = np.array([sum(sizes[:i]) for i in range(len(sizes))], dtype=np.int64)
        self._n_values = sum(sizes)
        # grow level by level, each level's R5.2 cuts in few calls: with the built-in R5.2 on
        # continuous features and no user rule (user rules see the nodes depth first, as always)
        self._batch = (self.transform_rule is None and self.transform_name == "R5.2"
                       and not self.discrete.any() and not callable(self.stop)
                       and not callable(self.select) and self.classify is None and self.feature_sampler is None)
        self.discrete_cuts = {}
        for j in np.nonzero(self.discrete)[0].tolist():
            u = np.unique(X[:, j])
            self.discrete_cuts[j] = (u[:-1] + u[1:]) / 2.0
        idx = np.arange(X.shape[0])
        avail = np.ones(X.shape[1], dtype=bool)
        # binary splits pass this very mask down: its features need no np.nonzero, nor a column gather
        self._all_avail, self._all_feats = avail, np.arange(X.shape[1])
        grow = self._grow_by_levels if self._batch else self._grow
        return grow(idx, list(self.top_level), avail, 0, {}, None)

    # -- what a node's labels say, counted once for the rules below
    def _value_counts(self, Yn: np.ndarray) -> list[list[int]]:
        """For each attribute, the number of the node's examples known to have each value."""
        known = Yn >= 0
        flat = (Yn + self._offsets)[known]
        cnt = np.bincount(flat, minlength=self._n_values).tolist()
        return [cnt[o: o + len(v)] for o, v in zip(self._offsets.tolist(), self.values)]

    # -- closing and opening attributes (OpenAttributes / ClosedAttributes of Fig. 14)
    def _open_closed(self, n: int, open_attrs: list[int], path: dict[int, int], vc: list[list[int]]):
        queue = list(open_attrs)
        new_open: list[int] = []
        closed: dict[int, int] = {}
        seen = set(queue) | set(path)
        while queue:
            a = queue.pop(0)
            counts = vc[a]
            if not any(counts):
                continue  # no example here tells this attribute: it cannot be learned below
            # closed only when every example knows the value and they agree: with
            # partly labelled data (UCI classes say nothing of part_status for a
            # collision) the known few must not close it for all
            if n in counts:
                first = counts.index(n)
                closed[a] = first
                for b in self.enabling.get((a, first), []):
                    if b not in seen:
                        seen.add(b)
                        queue.append(b)
            else:
                new_open.append(a)
        return new_open, closed

    def _majority(self, a: int, counts: np.ndarray, parent: dict[int, int] | None) -> int:
        """R2 for attribute ``a`` from the value counts of the examples that count."""
        if self.classify is not None:
            return int(self.classify(counts))
        if parent is not None and a in parent:
            counts_t = counts.copy()
            counts_t[parent[a]] += 0.5  # ties go to the parent's majority
            return int(counts_t.argmax())
        return int(counts.argmax())

    def _describe(self, path, closed, new_open, parent_desc, Yn, vc):
        """Closed values plus majority completion of the open attributes (with enabling).

        Each open attribute takes the majority value among the node's examples
        that agree with the values assigned so far (R2), so a value is never
        borrowed from examples of another branch of the hierarchy.

        Returns the description and the attributes completed by majority, in
        order. (Every example of the node has the path's and the closed values,
        so only the completed ones narrow the examples that agree.)
        """
        desc = dict(path)
        desc.update(closed)
        queue = list(new_open)
        seen = set(desc) | set(queue)
        agree = None  # the examples that agree with the completed values (all: None)
        folded = 0  # how many completed values agree holds: a mask is made only when needed
        assigned: list[int] = []
        while queue:
            a = queue.pop(0)
            if not any(vc[a]):
                continue  # no example of the node knows it (UCI labels say no collision type)
            if not assigned:
                counts = np.array(vc[a], dtype=np.float64)
            else:
                for b in assigned[folded:]:
                    cb = Yn[:, b]
                    ok = (cb < 0) | (cb == desc[b])
                    agree = ok if agree is None else agree & ok
                folded = len(assigned)
                col = Yn[agree, a]
                counts = np.bincount(col[col >= 0], minlength=len(self.values[a])).astype(np.float64)
            if not counts.any():
                continue
            v = self._majority(a, counts, parent_desc)
            desc[a] = v
            assigned.append(a)
            for b in self.enabling.get((a, v), []):
                if b not in seen:
                    seen.add(b)
                    queue.append(b)
        return desc, assigned

    def _node(self, kind, n, depth, closed, desc, Yn, vc, assigned=()):
        node = Node(self._next_id, kind, n, depth)
        self._next_id += 1
        node.closed = {self.attributes[a]: self.values[a][v] for a, v in closed.items()}
        node.description = {self.attributes[a]: self.values[a][v] for a, v in sorted(desc.items())}
        for a in desc:
            names = self.values[a]
            node.counts[self.attributes[a]] = {names[i]: c for i, c in enumerate(vc[a]) if c}
        if n:
            # the fraction of examples some value of the description is wrong for: only a
            # value completed by majority can be (the others every example here has)
            if not assigned:
                wrong = 0
            elif len(assigned) == 1:
                a = assigned[0]
                wrong = sum(vc[a]) - vc[a][desc[a]]
            else:
                w = None
                for a in assigned:
                    col = Yn[:, a]
                    wa = (col >= 0) & (col != desc[a])
                    w = wa if w is None else w | wa
                wrong = int(np.count_nonzero(w))
            node.error = wrong / n
        return node

    def _leaf(self, n, depth, closed, desc, hier, Yn, vc, assigned):
        return self._node(H_LEAF if hier else LEAF, n, depth, closed, desc, Yn, vc, assigned)

    def _feats(self, avail: np.ndarray) -> np.ndarray:
        return self._all_feats if avail is self._all_avail else np.nonzero(avail)[0]

    @staticmethod
    def _rows_cols(Xn: np.ndarray, known: np.ndarray, avail: np.ndarray, feats: np.ndarray) -> np.ndarray:
        """``Xn[known][:, feats]``: the column gather also gives the column-major layout that the
        R5 sums were measured (and kept bit-identical) with, and that _codes reads fastest."""
        return Xn[known][:, feats]

    def _prepare(self, tasks):
        """For each node to grow (a task of _expand): its labels, value counts, open and closed
        attributes, and the R5.2 cut matrices it will need, made for all the tasks at once.

        The cut matrices are made by few calls of _unit_cut_matrices (the arrays
        of a node are small, so one call for several nodes costs about what one
        node costs), up to _BATCH_ROWS examples a call; each is bit for bit the
        matrix the node would make itself.
        """
        pres, units, owners = [], [], []
        for cidx, open_attrs, avail, depth, path, _ in tasks:
            Yn = self.Y[cidx]
            n = len(cidx)
            vc = self._value_counts(Yn)
            new_open, closed = self._open_closed(n, open_attrs, path, vc)
            ready: dict[int, tuple] = {}
            pres.append((Yn, vc, new_open, closed, ready))
            feats = self._feats(avail)
            # the node's own tests before R5 (see _expand)
            if (n == 0 or not new_open or len(feats) == 0 or n < self.min_split
                    or (self.max_depth is not None and depth >= self.max_depth)):
                continue
            Xn = self.X[cidx]
            for a in new_open:
                col = Yn[:, a]
                known = col >= 0
                units.append((self._rows_cols(Xn, known, avail, feats), col[known]))
                owners.append((ready, a, len(self.values[a])))
        # consecutive units of the same width, up to _BATCH_ROWS examples a call
        groups: list[list[int]] = []
        rows = width = 0
        for i, (Xa, ya) in enumerate(units):
            if groups and (rows + len(ya) > _BATCH_ROWS or Xa.shape[1] != width):
                groups.append([])
                rows = 0
            if not groups:
                groups.append([])
            groups[-1].append(i)
            rows += len(ya)
            width = Xa.shape[1]
        for g in groups:
            if len(g) == 1:
                Xa, ya = units[g[0]]
                mats = [class_interval_cut_matrix(Xa, ya, owners[g[0]][2], self.significance)]
            else:
                # attributes with fewer values simply have absent classes up to the largest count
                mats = _unit_cut_matrices([units[i] for i in g], max(owners[i][2] for i in g), self.significance)
            for i, m in zip(g, mats):
                ready, a, _ = owners[i]
                ready[a] = (units[i][0], units[i][1], m)
        return pres

    def _grow(self, idx, open_attrs, avail, depth, path, parent_desc):
        """Grow depth first: the order in which user rules (stop, select, classify) see the nodes."""
        node, tasks = self._expand(idx, open_attrs, avail, depth, path, parent_desc)
        for task in tasks:
            node.children.append(self._grow(*task))
        return node

    def _grow_by_levels(self, idx, open_attrs, avail, depth, path, parent_desc):
        """Grow level by level, the cut matrices of each level's nodes made together (_prepare).

        The same tree as :meth:`_grow`: every node is expanded from the same
        task, and the ids are then given in depth-first order, as _grow gives them.
        """
        top: list[Node] = []
        level = [((idx, open_attrs, avail, depth, path, parent_desc), top)]
        pres: list = [None]
        while level:
            following = []
            for (task, siblings), pre in zip(level, pres):
                node, tasks = self._expand(*task, pre)
                siblings.append(node)
                following.extend((t, node.children) for t in tasks)
            level = following
            pres = self._prepare([t for t, _ in level])
        root = top[0]
        for i, node in enumerate(root.walk()):
            node.id = i
        return root

    def _expand(self, idx, open_attrs, avail, depth, path, parent_desc, pre=None):
        """One node: R1 (stop?), R5 and R3 (the best test), R1.2, R4. Returns the node and the
        tasks ``(idx, open_attrs, avail, depth, path, parent_desc)`` of its children (none for a
        leaf); ``pre`` is what _prepare made for it."""
        n = len(idx)
        if pre is None:
            Yn = self.Y[idx]
            vc = self._value_counts(Yn)
            new_open, closed = self._open_closed(n, open_attrs, path, vc)
            ready = {}
        else:  # made by _prepare
            Yn, vc, new_open, closed, ready = pre
        if n == 0:
            desc = dict(parent_desc or {})
            return self._node(LEAF, 0, depth, {}, desc, Yn, vc), []
        desc, assigned = self._describe(path, closed, new_open, parent_desc, Yn, vc)
        hier = self.hierarchical and bool(closed)
        feats = self._feats(avail)
        if self.feature_sampler is not None and len(feats):
            feats = np.sort(np.asarray(self.feature_sampler(feats), dtype=np.intp))
        if (not new_open or len(feats) == 0 or len(idx) < self.min_split
                or (self.max_depth is not None and depth >= self.max_depth)):
            return self._leaf(n, depth, closed, desc, hier, Yn, vc, assigned), []
        if callable(self.stop) and self.stop(self.X[idx], self.Y[idx][:, new_open]):
            return self._leaf(n, depth, closed, desc, hier, Yn, vc, assigned), []
        best = None  # (score, gain, attr, feature, cuts, table)
        Xn = self.X[idx]
        cost = None if self.cost is None else self.cost[feats]
        for a in new_open:
            na = len(self.values[a])
            got = ready.get(a)
            if got is not None:
                Xa, ya, cuts = got
            else:
                col = Yn[:, a]
                known = col >= 0
                ya = col[known]
                Xa = self._rows_cols(Xn, known, avail, feats)
                cuts = self._cut_matrix(Xa, ya, na, feats)  # (F, K)
            K = cuts.shape[1]
            if K == 0:
                continue
            codes = _codes(Xa, cuts, self.transform_name == "midpoints" and self.transform_rule is None)
            tables = _tables(codes, ya, K, na)
            if callable(self.select):
                for fi, j in enumerate(feats.tolist()):
                    valid = np.isfinite(cuts[fi])
                    if not valid.any():
                        continue
                    kk = int(valid.sum())
                    table = tables[fi, : kk + 1]
                    score = float(self.select(table, j))
                    if best is None or score > best[0] + 1e-12:
                        best = (score, info_gain(table), a, j, cuts[fi, :kk], table)
                continue
            if self.partition == "binary":
                gains, sides = _binary_gain(tables, cuts)  # (F, K)
                scores = gains if cost is None else gains / cost[:, None]
                flat = int(scores.argmax())
                fi, ki = divmod(flat, K)
                if not np.isfinite(scores[fi, ki]):
                    continue
                table = sides[:, fi, ki].copy()
                cand = (float(scores[fi, ki]), float(gains[fi, ki]), a, int(feats[fi]), cuts[fi, ki:ki + 1], table)
            else:
                valid_k = np.isfinite(cuts).sum(axis=1)
                gains = _multiway_gain(tables, valid_k)
                scores = gains if cost is None else gains / cost
                fi = int(scores.argmax())
                if not np.isfinite(scores[fi]):
                    continue
                kk = int(valid_k[fi])
                cand = (float(scores[fi]), float(gains[fi]), a, int(feats[fi]), cuts[fi, :kk], tables[fi, : kk + 1])
            if best is None or cand[0] > best[0] + 1e-12:
                best = cand
        if best is None or best[1] <= 1e-12:
            return self._leaf(n, depth, closed, desc, hier, Yn, vc, assigned), []
        score, gain, a, j, cuts, table = best
        p = independence_p_value(table)
        if self.stop == "R1.2":
            # "relevance" (default): stop unless the test is `confidence` sure the feature is relevant;
            # "literal": stop only when it is `confidence` sure the feature is irrelevant.
            irrelevant = p > (1.0 - self.confidence) if self.irrelevance == "relevance" else p > self.confidence
            if irrelevant:
                return self._leaf(n, depth, closed, desc, hier, Yn, vc, assigned), []
        node = self._node(H_NODE if hier else TEST, n, depth, closed, desc, Yn, vc, assigned)
        node.feature, node.attribute, node.cuts = j, self.attributes[a], np.asarray(cuts, dtype=np.float64)
        node.p_value, node.gain = p, gain
        codes = np.searchsorted(node.cuts, Xn[:, j], side="right")
        child_avail = avail if self.partition == "binary" else avail & (np.arange(len(avail)) != j)
        child_path = dict(path)
        child_path.update(closed)
        return node, [(idx[codes == k], new_open, child_avail, depth + 1, child_path, desc)
                      for k in range(len(node.cuts) + 1)]


def route(root: Node, X: np.ndarray) -> np.ndarray:
    """Leaf node id reached by each row of X."""
    out = np.empty(X.shape[0], dtype=np.int64)
    stack = [(root, np.arange(X.shape[0]))]
    while stack:
        node, rows = stack.pop()
        if node.is_leaf or len(rows) == 0:
            out[rows] = node.id
            continue
        codes = np.searchsorted(node.cuts, X[rows, node.feature], side="right")
        for k, child in enumerate(node.children):
            stack.append((child, rows[codes == k]))
    return out


def tree_statistics(root: Node) -> dict:
    """The statistics of the paper's Tables I, III and V."""
    kinds = [n.kind for n in root.walk()]
    decisions = kinds.count(TEST) + kinds.count(H_NODE)
    rules = kinds.count(LEAF) + kinds.count(H_LEAF)
    depth = max(n.depth for n in root.walk())
    return {
        "tree_nodes": len(kinds),
        "decisions": decisions,
        "rules": rules,
        "decisions_per_rule": decisions / rules if rules else 0.0,
        "taxonomy_nodes": kinds.count(H_NODE) + kinds.count(H_LEAF),
        "taxonomy_leaves": kinds.count(H_LEAF),
        "taxonomy_interior": kinds.count(H_NODE),
        "depth": depth,
    }


def leaf_paths(root: Node, feature_names: Sequence[str]):
    """For each leaf, in tree order: (leaf, conditions) with conditions {feature: (low, high)}."""
    out = []

    def rec(node, conds):
        if node.is_leaf:
            out.append((node, dict(conds)))
            return
        name = feature_names[node.feature]
        edges = np.r_[-np.inf, node.cuts, np.inf]
        for k, child in enumerate(node.children):
            lo, hi = conds.get(name, (-math.inf, math.inf))
            new = dict(conds)
            new[name] = (max(lo, float(edges[k])), min(hi, float(edges[k + 1])))
            rec(child, new)

    rec(root, {})
    return out
