"""A learned tree: its :class:`Node`, the node kinds, routing examples to leaves, the rules its leaves make.

Child ``k`` of a test node takes the examples whose value of the node's
feature lies in ``[cuts[k-1], cuts[k][``. CONDIS trees have TEST and LEAF
nodes; SKIL's concept hierarchy adds H_NODE and H_LEAF (nodes that determine
attribute values).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

TEST, LEAF, H_NODE, H_LEAF = "TEST", "LEAF", "H_NODE", "H_LEAF"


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



def _descend(root: Node, X: np.ndarray, on_test=None) -> np.ndarray:
    """Leaf node id reached by each row of X; ``on_test(node, rows, x, codes)`` at every test a
    group of rows passes (``x`` their values of the node's feature, ``codes`` the child each takes)."""
    out = np.empty(X.shape[0], dtype=np.int64)
    stack = [(root, np.arange(X.shape[0]))]
    while stack:
        node, rows = stack.pop()
        if node.is_leaf or len(rows) == 0:
            out[rows] = node.id
            continue
        x = X[rows, node.feature]
        codes = np.searchsorted(node.cuts, x, side="right")
        if on_test is not None:
            on_test(node, rows, x, codes)
        for k, child in enumerate(node.children):
            stack.append((child, rows[codes == k]))
    return out


def route(root: Node, X: np.ndarray) -> np.ndarray:
    """Leaf node id reached by each row of X."""
    return _descend(root, X)


def route_nearness(root: Node, X: np.ndarray, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Leaf node id reached by each row of ``X`` and how far the row lies from the cuts on its path:
    the least ``|x_j − cut| / scale_j`` over the tests it passed (``inf`` at a tree of one leaf).

    The nearest cut on a path is a bound of the leaf's interval on that feature, so the figure is
    also the least of ``(x − low) / scale`` and ``(high − x) / scale`` over the leaf's conditions
    (what the exported rules compute, with the same floating-point steps).
    """
    near = np.full(X.shape[0], np.inf)

    def on_test(node, rows, x, codes):
        s = scale[node.feature]
        if len(node.cuts) == 1:  # a binary test: its one cut is the nearest (|x − c| is x − c or c − x exactly)
            d = np.abs(x - node.cuts[0]) / s
        else:
            edges = np.r_[-np.inf, node.cuts, np.inf]
            d = np.minimum((x - edges[codes]) / s, (edges[codes + 1] - x) / s)  # -inf sides give +inf
        np.minimum(near[rows], d, out=d)
        near[rows] = d

    return _descend(root, X, on_test), near


def binary_arrays(root: Node):
    """The tree as arrays for :func:`route_binary`, or None when a test has more than one cut:
    per node (walk order) its feature (-1 at a leaf), cut, left and right child, and id."""
    nodes = list(root.walk())
    pos = {id(n): i for i, n in enumerate(nodes)}
    k = len(nodes)
    feature, cut = np.full(k, -1, dtype=np.intp), np.zeros(k)
    left, right = np.zeros(k, dtype=np.intp), np.zeros(k, dtype=np.intp)
    for i, n in enumerate(nodes):
        if n.is_leaf:
            continue
        if len(n.cuts) != 1 or len(n.children) != 2:
            return None
        feature[i], cut[i] = n.feature, n.cuts[0]
        left[i], right[i] = pos[id(n.children[0])], pos[id(n.children[1])]
    return feature, cut, left, right, np.array([n.id for n in nodes], dtype=np.int64)


def route_binary(arrays, X: np.ndarray, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`route_nearness` of a tree of binary tests (``arrays`` from :func:`binary_arrays`): the
    same leaf ids and distances, all rows taken one level down at a time instead of node by node."""
    feature, cut, left, right, ids = arrays
    n = X.shape[0]
    at = np.zeros(n, dtype=np.intp)
    near = np.full(n, np.inf)
    rows = np.arange(n)
    while rows.size:
        nd = at[rows]
        f = feature[nd]
        inner = f >= 0
        if not inner.all():
            rows, nd, f = rows[inner], nd[inner], f[inner]
            if not rows.size:
                break
        x = X[rows, f]
        c = cut[nd]
        d = np.abs(x - c) / scale[f]
        np.minimum(near[rows], d, out=d)
        near[rows] = d
        at[rows] = np.where(x < c, left[nd], right[nd])
    return ids[at], near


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
