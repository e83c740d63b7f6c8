"""The induction engine shared by CONDIS and SKIL (Fig. 14): growing a tree and reading it.

- :mod:`learning.tree.node` — :class:`Node`, the node kinds, :func:`route`, :func:`route_nearness` (and :func:`route_binary`,
  its level-at-a-time form for binary trees), :func:`leaf_paths`, :func:`tree_statistics`
- :mod:`learning.tree.growth` — :class:`Inducer`, the recursive procedure (R1, R3, R4, R5 at each node)
- :mod:`learning.tree.flat` — its fast path for flat trees of binary midpoint tests (the same trees)
- :mod:`learning.tree.partition` — R5's transformations by name and R4's partition of a node's examples
- :mod:`learning.tree.gain` — R3's information gain, multiway and binary
- :mod:`learning.tree.stop` — R1.2's chi-square test of independence

Users reach it through :class:`~learning.condis.Condis` and :class:`~learning.skil.Skil`.
"""
from learning.tree.gain import entropy_rows, info_gain
from learning.tree.growth import Inducer
from learning.tree.node import (H_LEAF, H_NODE, LEAF, TEST, Node, binary_arrays, leaf_paths, route, route_binary,
                               route_nearness, tree_statistics)
from learning.tree.partition import TRANSFORMS
from learning.tree.stop import independence_p_value

__all__ = ["H_LEAF", "H_NODE", "LEAF", "TEST", "TRANSFORMS", "Inducer", "Node", "binary_arrays", "entropy_rows",
           "independence_p_value", "info_gain", "leaf_paths", "route", "route_binary", "route_nearness",
           "tree_statistics"]
