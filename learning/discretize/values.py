"""Qualitative values: the intervals that a feature's cut points define, and the padded cut matrices.

The qualitative values of cuts ``c1 < ... < ck`` are ``]-inf, c1[``,
``[c1, c2[``, ..., ``[ck, +inf[``. A cut matrix holds the cuts of several
features, one row each, padded with ``+inf`` to the longest row.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def sturges(n: int) -> int:
    """Number of histogram intervals for ``n`` values: ``1 + ceil(log2 n)`` (1 for n <= 1)."""
    return 1 if n <= 1 else 1 + int(math.ceil(math.log2(n)))


@dataclass(frozen=True)
class QualitativeValue:
    """One qualitative value of a feature: the interval ``[low, high[``."""

    feature: str
    index: int
    low: float
    high: float

    @property
    def name(self) -> str:
        return str(self)

    def contains(self, v: float) -> bool:
        return self.low <= v < self.high

    def __str__(self) -> str:
        lo = "]-inf" if self.low == -np.inf else f"[{self.low:.6g}"
        hi = "+inf[" if self.high == np.inf else f"{self.high:.6g}["
        return f"{self.feature} in {lo}, {hi}"


def qualitative_values(feature: str, cuts) -> list[QualitativeValue]:
    """The qualitative values (intervals) that ``cuts`` define for ``feature``."""
    edges = np.r_[-np.inf, np.asarray(cuts, dtype=np.float64), np.inf]
    return [QualitativeValue(feature, i, float(a), float(b)) for i, (a, b) in enumerate(zip(edges[:-1], edges[1:]))]



def pad_cuts(cuts: list[np.ndarray]) -> np.ndarray:
    """A list of cut arrays as one (features, K) matrix padded with ``+inf``."""
    k = max((len(c) for c in cuts), default=0)
    out = np.full((len(cuts), k), np.inf)
    for j, c in enumerate(cuts):
        c = np.unique(np.asarray(c, dtype=np.float64))
        out[j, : len(c)] = c
    return out


def unpad_cuts(matrix: np.ndarray) -> list[np.ndarray]:
    """The inverse of :func:`pad_cuts`."""
    return [row[np.isfinite(row)] for row in matrix]

