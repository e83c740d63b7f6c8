"""R4 and R5 at a node: the transformations that give a feature's cut points, and the partition they make.

:data:`TRANSFORMS` names the R5 rules (R5.1 blind equal width, R5.2 the
paper's class intervals, and midpoints between values); the partition of the
examples into qualitative values is :func:`_codes`, and the contingency tables
that R3 scores are :func:`_tables`.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from learning.discretize import (class_interval_cut_matrix, class_interval_cuts, equal_width_cut_matrix,
                                 equal_width_cuts, midpoint_cuts)


TRANSFORMS: dict[str, Callable] = {"R5.1": equal_width_cuts, "R5.2": class_interval_cuts,
                                   "midpoints": midpoint_cuts}
#: the same rules, returning padded cut matrices (the fast path)
MATRIX = {"R5.1": equal_width_cut_matrix, "R5.2": class_interval_cut_matrix}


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

