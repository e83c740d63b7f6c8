"""Tree growth, the induction procedure shared by CONDIS and SKIL.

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

from typing import Callable, Sequence

import numpy as np

from learning.discretize import (class_interval_cut_matrix, equal_width_cut_matrix, midpoint_cut_matrix, pad_cuts,
                                 unit_cut_matrices)
from learning.tree.flat import fits, grow_flat_midpoints
from learning.tree.gain import _binary_gain, _multiway_gain, info_gain
from learning.tree.node import H_LEAF, H_NODE, LEAF, TEST, Node
from learning.tree.partition import _codes, _tables
from learning.tree.stop import independence_p_value

#: children's cut matrices are made in one call up to this many examples in all; above it
#: the work is in the rows, and one call per child saves the copies of concatenating them
#: (measured on 30,000 synthetic examples: 5% faster fits than batching every split)
_BATCH_ROWS = 4096


class Inducer:
    """Grows one tree; see the module docstring. All arguments are already validated."""

    #: grow flat midpoint trees on the fast path of :mod:`learning.tree.flat` (the same trees)
    fast = True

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
        if self.fast and fits(self, X, Y):
            return grow_flat_midpoints(self, X, Y)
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

        The cut matrices are made by few calls of unit_cut_matrices (the arrays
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
                mats = unit_cut_matrices([units[i] for i in g], max(owners[i][2] for i in g), self.significance)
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

    def _best_test(self, Xn, Yn, new_open, avail, feats, ready):
        """R5 and R3 at a node: the best ``(score, gain, attribute, feature, cuts, table)`` over the
        open attributes and available features, or None when no feature has a cut."""
        best = None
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
        return best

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
        Xn = self.X[idx]
        best = self._best_test(Xn, Yn, new_open, avail, feats, ready)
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

