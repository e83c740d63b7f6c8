"""R5.2, first step (Fig. 12): fitting distributions to each class's values, the interval where each class occurs.

For each class: a histogram of the class's values with ``sturges(N_class)``
intervals; normal, exponential and uniform distributions fitted to the values
and compared by the chi-square statistic ``Σ (N_i − N·q_i)² / (N·q_i)``; the
best fit (lowest χ²) gives the interval where the class really occurs, the
central ``1 − significance`` of the fitted distribution, clipped to the
values seen. Vectorised over features, classes and (for the inducer's
batches) several nodes at once.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr, ndtri

from learning.discretize.values import sturges

#: distributions R5.2 fits, in the order of ties
DISTRIBUTIONS = ("normal", "exponential", "uniform")
DEFAULT_SIGNIFICANCE = 0.02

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


_Z: dict[float, float] = {}


def _z_of(significance: float) -> float:
    """The two-sided normal quantile for ``significance`` (cached: a scipy call on a scalar costs ~10 us)."""
    z = _Z.get(significance)
    if z is None:
        z = _Z[significance] = float(ndtri(1.0 - significance / 2.0))
    return z


def class_intervals(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE):
    """Per class and column, the interval where the class occurs: arrays (n_classes, f) low, high.

    A class with no example at the node gets NaN bounds. All classes and
    columns are fitted at once (histograms padded to the largest Sturges
    count); the result is the same as :func:`fit_distributions` per class.
    """
    got = _present_intervals(X, y, n_classes, significance)
    f = np.shape(X)[1]
    if got is None:
        return np.full((n_classes, f), np.nan), np.full((n_classes, f), np.nan)
    present, pick_lo, pick_hi = got
    if present is None:
        return pick_lo, pick_hi
    low = np.full((n_classes, f), np.nan)
    high = np.full((n_classes, f), np.nan)
    low[present] = pick_lo
    high[present] = pick_hi
    return low, high


def _present_intervals(X, y, n_classes: int, significance: float, unit_classes: int | None = None):
    """:func:`class_intervals` of the classes present only: (present, low, high), low and high
    (P, f); ``present`` is None when all ``n_classes`` are. None when no class is.

    With ``unit_classes`` = C, the classes are the groups ``u * C + c`` of several
    nodes ("units") at once; each unit's histograms are padded to its own
    largest Sturges count, as a call for that unit alone would pad them (a sum
    over more padding bins can round differently).
    """
    # The arrays at a node are small (a few classes x 30 features x 8 bins):
    # the cost is the number of numpy calls, not their size. So the per-class
    # figures (counts, Sturges numbers, starts) are Python lists, and only
    # ufuncs and array methods are used (np.clip, np.flatnonzero and the like
    # go through slow Python wrappers). The float arithmetic is the one of
    # fit_distributions, operation for operation, so the cuts are bit-identical.
    X = np.asarray(X, dtype=np.float64)
    y = np.asarray(y, dtype=np.int64)
    got = _class_histograms(X, y, n_classes)
    if got is None:
        return None
    m_all, kc_l, K, kc, m, lo, hi, mean, std, w, ok, counts = got
    P, counts_all = len(kc_l), m_all.tolist()
    q, valid, s, rising, scale = _fit_masses(lo, hi, mean, std, w, kc, K, counts.shape)
    spans = _unit_spans(counts_all, kc_l, K, unit_classes)
    chi2 = _chi_square(q, counts, m, valid, spans)
    best = chi2.argmin(axis=0)
    z = _z_of(significance)
    tail = scale * -math.log(significance)
    # 0 normal, 1 exponential, 2 uniform: the interval of the best-fitting distribution
    # (a column that is not ok keeps the observed range, as the uniform fit does)
    b0, b1 = (best == 0) & ok, (best == 1) & ok
    zs = z * s
    pick_lo = np.where(b0, mean - zs, np.where(b1, np.where(rising, lo, hi - tail), lo))
    pick_hi = np.where(b0, mean + zs, np.where(b1, np.where(rising, lo + tail, hi), hi))
    np.maximum(pick_lo, lo, out=pick_lo)
    np.minimum(pick_lo, hi, out=pick_lo)
    np.maximum(pick_hi, lo, out=pick_hi)
    np.minimum(pick_hi, hi, out=pick_hi)
    if P == n_classes == len(counts_all):
        return None, pick_lo, pick_hi
    return m_all.nonzero()[0], pick_lo, pick_hi


def _class_histograms(X: np.ndarray, y: np.ndarray, n_classes: int):
    """The present classes' ranges, moments and Sturges histograms of every column (None: no class).

    Returns ``(m_all, kc_l, K, kc, m, lo, hi, mean, std, w, ok, counts)``: the
    count of every class, the Sturges numbers of the present ones (list and
    array) and their largest, then per present class and column: its count,
    range, mean, deviation, histogram width, whether a fit is possible, and
    the bin counts (P, f, K).
    """
    n, f = X.shape
    m_all = np.bincount(y, minlength=n_classes)
    counts_all = m_all.tolist()
    mi_l = [c for c in counts_all if c]
    P = len(mi_l)
    if P == 0:
        return None
    order = y.argsort(kind="stable")
    Xs = X[order]
    if P == n_classes:
        pos = y[order]  # row -> its class, which is its position among the present ones
    else:
        rank, r = [], 0  # class -> its position among the present ones
        for c in counts_all:
            rank.append(r)
            r += c > 0
        pos = np.array(rank, dtype=np.intp)[y[order]]
    starts_l = [0] * P
    for i in range(1, P):
        starts_l[i] = starts_l[i - 1] + mi_l[i - 1]
    starts = np.array(starts_l, dtype=np.intp)
    m = np.array(mi_l, dtype=np.float64)
    lo = np.minimum.reduceat(Xs, starts, axis=0)
    hi = np.maximum.reduceat(Xs, starts, axis=0)
    mean = np.add.reduceat(Xs, starts, axis=0) / m[:, None]
    dev = Xs - mean[pos]
    var = np.add.reduceat(dev * dev, starts, axis=0) / np.array([max(v - 1.0, 1.0) for v in mi_l])[:, None]
    std = np.sqrt(var)
    width = hi - lo
    wide = width > 0
    ok = wide & np.array([v >= 2 for v in mi_l])[:, None]
    kc_l = [sturges(v) for v in mi_l]
    K = max(kc_l)
    kc = np.array(kc_l, dtype=np.int64)
    w = np.where(wide, width, 1.0)
    krow = kc[pos][:, None]
    idx = ((Xs - lo[pos]) / w[pos] * krow).astype(np.int64)
    np.maximum(idx, 0, out=idx)
    np.minimum(idx, krow - 1, out=idx)
    idx += (pos * (f * K))[:, None] + np.arange(0, f * K, K)[None, :]
    counts = np.bincount(idx.ravel(), minlength=P * f * K).reshape(P, f, K)
    return m_all, kc_l, K, kc, m, lo, hi, mean, std, w, ok, counts


def _fit_masses(lo, hi, mean, std, w, kc, K: int, shape):
    """Each distribution's mass in each histogram bin, ``(q, valid, s, rising, scale)``: q (3, P, f, K)
    for the normal, the exponential (on the side of the skew) and the uniform, 0 in padding bins."""
    steps = np.arange(K + 1)[None, :] / kc[:, None]
    edges = lo[:, :, None] + w[:, :, None] * steps[:, None, :]
    valid = (np.arange(K)[None, :] < kc[:, None])[:, None, :]
    s = np.where(std > 0, std, w)
    cdf = np.empty((2,) + edges.shape)  # the normal and exponential CDFs at the bin edges
    ndtr((edges - mean[:, :, None]) / s[:, :, None], out=cdf[0])
    # exponential on the side of the skew: rising from the minimum or from the maximum
    above, below = mean - lo, hi - mean
    rising = above <= below
    scale = np.where(rising, above, below)
    scale = np.where(scale > 0, scale, w)
    dist_from = np.where(rising[:, :, None], edges - lo[:, :, None], hi[:, :, None] - edges)
    np.maximum(dist_from, 0.0, out=dist_from)
    np.subtract(1.0, np.exp(-dist_from / scale[:, :, None]), out=cdf[1])
    q = np.empty((3,) + shape)
    np.subtract(cdf[..., 1:], cdf[..., :-1], out=q[:2])
    np.abs(q[:2], out=q[:2])  # the normal's masses are >= 0 already: abs changes no bit of them
    q[2] = 1.0
    q *= valid[None]  # padding bins of classes with fewer intervals hold nothing
    return q, valid, s, rising, scale


def _unit_spans(counts_all: list[int], kc_l: list[int], K: int, unit_classes: int | None):
    """``[first group, end group, bins]`` of each unit where units pad differently, else None."""
    spans = None
    if unit_classes is not None:
        # (first group, end group, bins) of each unit, its groups being contiguous (sorted)
        units: dict[int, list[int]] = {}
        g = 0
        for c, cnt in enumerate(counts_all):
            if cnt:
                u = units.setdefault(c // unit_classes, [g, g, 0])
                u[1] = g + 1
                u[2] = max(u[2], kc_l[g])
                g += 1
        spans = list(units.values())
        if all(sp[2] == K for sp in spans):
            spans = None  # one padding for all: the plain sums are the units' own
    return spans


def _chi_square(q, counts, m, valid, spans):
    """The chi-square statistic (3, P, f) of each fit, the masses normalised to the observed range."""
    if spans is None:
        q /= np.maximum(q.sum(axis=3, keepdims=True), 1e-300)  # mass within the observed range
    else:
        qs = np.empty(q.shape[:3] + (1,))
        for a, b, k in spans:
            qs[:, a:b] = q[:, a:b, :, :k].sum(axis=3, keepdims=True)
        q /= np.maximum(qs, 1e-300)
    np.maximum(q, 1e-9, out=q)
    mq = m[None, :, None, None] * q
    r = counts[None] - mq
    r *= r
    r /= mq
    r *= valid[None]
    if spans is None:
        chi2 = r.sum(axis=3)  # (3, P, f)
    else:
        chi2 = np.empty(r.shape[:3])
        for a, b, k in spans:
            chi2[:, a:b] = r[:, a:b, :, :k].sum(axis=3)
    return chi2

