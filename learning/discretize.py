"""Signals to symbols: turning a continuous feature into qualitative values (§IV-A-1, §V-B-2).

Both transformations of the paper's rule R5 are here. Each takes the feature
values of the examples at a node and returns *cut points*: the qualitative
values are the intervals ``]-inf, c1[``, ``[c1, c2[``, ..., ``[ck, +inf[``.

R5.1, "blind" discretisation (:func:`equal_width_cuts`)
    ``sturges(N) = 1 + ceil(log2 N)`` intervals of equal width between the
    smallest and largest value (the same count as ``numpy.histogram(bins="sturges")``).
R5.2, the paper's method (:func:`class_interval_cuts`, Fig. 12)
    For each class: a histogram of the class's values with ``sturges(N_class)``
    intervals; normal, exponential and uniform distributions fitted to the
    values and compared by the chi-square statistic
    ``Σ (N_i − N·q_i)² / (N·q_i)``; the best fit (lowest χ²) gives the interval
    where the class really occurs, the central ``1 − significance`` of the
    fitted distribution, which drops the values the class takes only rarely;
    that interval is clipped to the values seen. The default significance
    rate is 0.02 (the central 98 %): with the few dozen examples per class of
    the paper's data, 95 % intervals drop values the class does take (measured
    in ``bench/bench_learning.py`` on LP1, LP4 and synthetic traces). The
    qualitative values of the feature are the pieces into which all class
    intervals cut the line (their intersections); neighbouring pieces where
    the same classes occur are merged, and a gap where no class occurs is
    split at its middle between its neighbours.

Everything is vectorised over features: one call handles all columns of the
examples at a node.

>>> import numpy as np
>>> sturges(117), sturges(88), sturges(1)
(8, 8, 1)
>>> x = np.r_[np.linspace(0, 1, 20), np.linspace(5, 6, 20)][:, None]
>>> y = np.r_[np.zeros(20, int), np.ones(20, int)]
>>> cuts = class_interval_cuts(x, y, 2)[0]
>>> [float(c) for c in cuts]      # one boundary, in the gap between the two classes
[3.0]
>>> [str(v) for v in qualitative_values("mean_Fz_2of3", cuts)]
['mean_Fz_2of3 in ]-inf, 3[', 'mean_Fz_2of3 in [3, +inf[']
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr, ndtri

__all__ = [
    "DISTRIBUTIONS",
    "DistributionFit",
    "QualitativeValue",
    "class_interval_cuts",
    "class_intervals",
    "equal_width_cuts",
    "fit_distributions",
    "qualitative_values",
    "sturges",
]

#: distributions R5.2 fits, in the order of ties
DISTRIBUTIONS = ("normal", "exponential", "uniform")
DEFAULT_SIGNIFICANCE = 0.02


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


# ------------------------------------------------------------------ R5.1

def equal_width_cuts(X, y=None, n_classes=None) -> list[np.ndarray]:
    """R5.1: ``sturges(N) − 1`` equally spaced cuts per column of ``X`` (n, f)."""
    X = np.asarray(X, dtype=np.float64)
    n = X.shape[0]
    k = sturges(n)
    lo, hi = X.min(axis=0), X.max(axis=0)
    steps = np.arange(1, k, dtype=np.float64) / k
    out = []
    for j in range(X.shape[1]):
        if hi[j] > lo[j]:
            out.append(lo[j] + (hi[j] - lo[j]) * steps)
        else:
            out.append(np.empty(0))
    return out


# ------------------------------------------------------------------ R5.2

@dataclass(frozen=True)
class DistributionFit:
    """Result of fitting one class's values of one feature."""

    distribution: str
    chi2: dict[str, float]
    low: float
    high: float


def _fit_block(Xc: np.ndarray, significance: float):
    """Fit the three distributions to each column of Xc (m, f), vectorised.

    Returns (chi2 (3, f), best index (f,), low (f,), high (f,)).
    """
    m, f = Xc.shape
    lo, hi = Xc.min(axis=0), Xc.max(axis=0)
    mean = Xc.mean(axis=0)
    width = hi - lo
    k = sturges(m)
    chi2 = np.full((3, f), np.inf)
    low, high = lo.copy(), hi.copy()
    best = np.full(f, 2)  # a constant column: uniform on one point
    ok = width > 0
    if m < 2 or not np.any(ok):
        return chi2, best, low, high
    w = np.where(ok, width, 1.0)
    idx = np.clip(((Xc - lo) / w * k).astype(np.int64), 0, k - 1)  # bin of each value
    counts = np.zeros((f, k))
    np.add.at(counts, (np.broadcast_to(np.arange(f), (m, f)), idx), 1.0)
    edges = lo[:, None] + w[:, None] * (np.arange(k + 1) / k)[None, :]  # (f, k+1)
    std = Xc.std(axis=0, ddof=1)
    s = np.where(std > 0, std, w)
    cdf_n = ndtr((edges - mean[:, None]) / s[:, None])
    # exponential on the side of the skew: rising from the minimum or from the maximum
    rising = (mean - lo) <= (hi - mean)
    scale = np.where(rising, mean - lo, hi - mean)
    scale = np.where(scale > 0, scale, w)
    dist_from = np.where(rising[:, None], edges - lo[:, None], hi[:, None] - edges)
    cdf_e = 1.0 - np.exp(-np.maximum(dist_from, 0.0) / scale[:, None])
    q = np.empty((3, f, k))
    q[0] = np.diff(cdf_n, axis=1)
    q[1] = np.abs(np.diff(cdf_e, axis=1))
    q[2] = 1.0 / k
    q /= np.maximum(q.sum(axis=2, keepdims=True), 1e-300)  # mass within the observed range
    q = np.maximum(q, 1e-9)
    chi2 = (((counts[None] - m * q) ** 2) / (m * q)).sum(axis=2)
    chi2[:, ~ok] = np.inf
    best = np.where(ok, np.argmin(chi2, axis=0), 2)
    z = float(ndtri(1.0 - significance / 2.0))
    tail = scale * -math.log(significance)
    lows = np.stack([mean - z * s, np.where(rising, lo, hi - tail), lo])
    highs = np.stack([mean + z * s, np.where(rising, lo + tail, hi), hi])
    cols = np.arange(f)
    low = np.where(ok, np.clip(lows[best, cols], lo, hi), lo)
    high = np.where(ok, np.clip(highs[best, cols], lo, hi), hi)
    return chi2, best, low, high


def fit_distributions(x, significance: float = DEFAULT_SIGNIFICANCE) -> DistributionFit:
    """Fit normal, exponential and uniform to the values ``x`` of one class; keep the lowest χ².

    >>> rng = np.random.default_rng(1)
    >>> fit_distributions(rng.uniform(0, 10, 400)).distribution
    'uniform'
    """
    x = np.asarray(x, dtype=np.float64).reshape(-1, 1)
    chi2, best, low, high = _fit_block(x, significance)
    return DistributionFit(DISTRIBUTIONS[int(best[0])], {d: float(chi2[i, 0]) for i, d in enumerate(DISTRIBUTIONS)},
                           float(low[0]), float(high[0]))


def class_intervals(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE):
    """Per class and column, the interval where the class occurs: arrays (n_classes, f) low, high.

    A class with no example at the node gets NaN bounds.
    """
    X = np.asarray(X, dtype=np.float64)
    y = np.asarray(y)
    f = X.shape[1]
    low = np.full((n_classes, f), np.nan)
    high = np.full((n_classes, f), np.nan)
    for c in range(n_classes):
        Xc = X[y == c]
        if len(Xc):
            _, _, low[c], high[c] = _fit_block(Xc, significance)
    return low, high


def _cuts_from_intervals(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Cut points from class intervals [lo_c, hi_c] of one feature (NaN rows ignored).

    The distinct interval ends split the line into pieces; a piece's class set
    is the classes whose interval covers it. Where the set changes from one
    non-empty piece to the next, a cut is placed: at the shared end when the
    pieces touch, else in the middle of the empty stretch between them. A
    class that takes a single value gets a tiny interval around it (so a
    feature constant within a class still separates it).
    """
    keep = ~np.isnan(lo)
    lo, hi = lo[keep].copy(), hi[keep].copy()
    if len(lo) < 2:
        return np.empty(0)
    point = lo == hi
    if point.any():
        span = float(np.max(hi) - np.min(lo))
        delta = 1e-9 * (span if span > 0 else max(1.0, float(np.max(np.abs(lo)))))
        lo[point] -= delta
        hi[point] += delta
    ends = np.unique(np.r_[lo, hi])
    a, b = ends[:-1], ends[1:]
    present = (lo[None, :] < b[:, None]) & (hi[None, :] > a[:, None])  # (pieces, classes)
    cuts: list[float] = []
    prev = -1
    for i in range(len(a)):
        if not present[i].any():
            continue
        if prev >= 0 and not np.array_equal(present[i], present[prev]):
            cuts.append(float(a[i]) if b[prev] == a[i] else float((b[prev] + a[i]) / 2.0))
        prev = i
    return np.unique(np.asarray(cuts, dtype=np.float64))


def class_interval_cuts(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> list[np.ndarray]:
    """R5.2: the cut points of each column of ``X`` (n, f) from the intervals of the classes ``y`` (codes)."""
    low, high = class_intervals(X, y, n_classes, significance)
    return [_cuts_from_intervals(low[:, j], high[:, j]) for j in range(low.shape[1])]
