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
    "midpoint_cut_matrix",
    "midpoint_cuts",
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
    return unpad_cuts(equal_width_cut_matrix(X))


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


def _cut_matrix_from_intervals(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Cut points of every feature from class intervals ``lo``, ``hi`` (classes, features).

    The distinct interval ends split the line into pieces; a piece's class set
    is the classes whose interval covers it. Where the set changes from one
    non-empty piece to the next, a cut is placed: at the shared end when the
    pieces touch, else in the middle of the empty stretch between them. A
    class that takes a single value gets a tiny interval around it (so a
    feature constant within a class still separates it). NaN rows (classes
    absent from the node) are ignored.

    Returns an array (features, K) of sorted cuts padded with ``+inf``.
    Vectorised over features.
    """
    # As in class_intervals: few numpy calls, ufuncs and methods only (nanmax,
    # np.diff, np.any... are Python wrappers that cost more than the work here).
    lo = np.asarray(lo, dtype=np.float64).T  # (F, C), views: nothing below writes into them
    hi = np.asarray(hi, dtype=np.float64).T
    F, C = lo.shape
    absent = np.isnan(lo)
    point = lo == hi  # False for the NaN of absent classes
    if point.any():
        # fmax/fmin skip NaN; every row has a class present (a point one)
        span = np.fmax.reduce(hi, axis=1) - np.fmin.reduce(lo, axis=1)
        scale = np.where(span > 0, span, np.maximum(1.0, np.fmax.reduce(np.abs(lo), axis=1)))
        # never wider than a quarter of the closest two distinct ends: widening keeps their order
        e = np.concatenate((lo, hi), axis=1)
        e.sort(axis=1)
        d = e[:, 1:] - e[:, :-1]
        gap = np.minimum.reduce(np.where(d > 0, d, np.inf), axis=1, initial=np.inf)
        delta = np.minimum(1e-9 * scale, gap / 4.0)[:, None]
        lo = np.where(point, lo - delta, lo)
        hi = np.where(point, hi + delta, hi)
    # absent classes: an empty interval far away that covers no piece
    any_absent = absent.any()
    if any_absent:
        lo_c = np.where(absent, np.inf, lo)
        hi_c = np.where(absent, -np.inf, hi)
        ends = np.concatenate((lo, np.where(absent, np.nan, hi)), axis=1)
    else:
        lo_c, hi_c = lo, hi
        ends = np.concatenate((lo, hi), axis=1)
    ends.sort(axis=1)
    a, b = ends[:, :-1], ends[:, 1:]  # pieces (F, P); NaN sorts last
    P = a.shape[1]
    if P == 0:
        return np.full((F, 0), np.inf)
    present = (lo_c[:, None, :] < b[:, :, None]) & (hi_c[:, None, :] > a[:, :, None])  # (F, P, C)
    nonempty = present.any(axis=2) & (b > a)
    idx = np.where(nonempty, np.arange(P)[None, :], -1)
    last = np.maximum.accumulate(idx, axis=1)
    prev = np.empty_like(last)
    prev[:, 0] = -1
    prev[:, 1:] = last[:, :-1]
    has_prev = nonempty & (prev >= 0)
    pi = np.maximum(prev, 0)
    rows = np.arange(F)[:, None]
    if C <= 8:
        # each piece's class set as one byte (its bits), compared at once
        code = np.packbits(present, axis=2).reshape(F, P)
        changed = has_prev & (code != code[rows, pi])
    else:
        changed = has_prev & (present != present[rows, pi]).any(axis=2)
    b_prev = b[rows, pi]
    cut = np.where(b_prev == a, a, (b_prev + a) / 2.0)
    cut = np.where(changed, cut, np.inf)
    cut.sort(axis=1)
    # rows are sorted, so the column minima are too: k = the columns holding a finite cut
    k = int(cut.min(axis=0).searchsorted(np.inf)) if F else 0
    return cut[:, :k]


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


def class_interval_cut_matrix(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> np.ndarray:
    """R5.2 cuts of every column of ``X`` as a padded matrix (see :func:`class_interval_cuts`)."""
    # classes absent from the node add nothing to the pieces: leave them out
    got = _present_intervals(X, y, n_classes, significance)
    if got is None:
        return np.full((np.shape(X)[1], 0), np.inf)
    return _cut_matrix_from_intervals(got[1], got[2])


def unit_cut_matrices(units, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> list[np.ndarray]:
    """R5.2 cut matrices of several nodes at once: ``units`` is a list of ``(X, y)`` with the same
    columns, ``y`` codes below ``n_classes``, none empty. Each matrix is the one
    :func:`class_interval_cut_matrix` gives for that unit alone, bit for bit; one call costs
    about what one node costs, the arrays being small (the inducer batches a split's children)."""
    U = len(units)
    X = np.concatenate([u[0] for u in units])
    y = np.concatenate([np.asarray(u[1], dtype=np.int64) + i * n_classes for i, u in enumerate(units)])
    f = X.shape[1]
    G = U * n_classes
    present, lo, hi = _present_intervals(X, y, G, significance, unit_classes=n_classes)
    if present is not None:  # absent classes as NaN rows: they add nothing to the pieces
        lo_all, hi_all = np.full((G, f), np.nan), np.full((G, f), np.nan)
        lo_all[present], hi_all[present] = lo, hi
        lo, hi = lo_all, hi_all
    # one row of the cut matrix per (unit, feature): rows are independent in _cut_matrix_from_intervals
    rows_lo = lo.reshape(U, n_classes, f).transpose(1, 0, 2).reshape(n_classes, U * f)
    rows_hi = hi.reshape(U, n_classes, f).transpose(1, 0, 2).reshape(n_classes, U * f)
    cut = _cut_matrix_from_intervals(rows_lo, rows_hi)
    out = []
    for i in range(U):
        block = cut[i * f:(i + 1) * f]
        k = int(block.min(axis=0).searchsorted(np.inf)) if block.shape[1] else 0
        out.append(block[:, :k])
    return out


def equal_width_cut_matrix(X, y=None, n_classes=None) -> np.ndarray:
    """R5.1 cuts of every column of ``X`` as a padded matrix (see :func:`equal_width_cuts`)."""
    X = np.asarray(X, dtype=np.float64)
    k = sturges(X.shape[0])
    lo, hi = X.min(axis=0), X.max(axis=0)
    steps = np.arange(1, k, dtype=np.float64) / k
    out = lo[:, None] + (hi - lo)[:, None] * steps[None, :]
    out[hi <= lo] = np.inf
    return out


#: at most this many midpoint cuts per feature (above it, the midpoints at evenly spaced ranks)
MAX_MIDPOINTS = 255


def midpoint_cut_matrix(X, y=None, n_classes=None) -> np.ndarray:
    """Every midpoint between two successive distinct values of each column, as a padded matrix.

    Not one of the paper's rules: the cuts a CART/C4.5 tree tries. With more
    than :data:`MAX_MIDPOINTS` distinct values, the midpoints at evenly spaced
    ranks among them.
    """
    X = np.asarray(X, dtype=np.float64)
    n, f = X.shape
    if n < 2:
        return np.full((f, 0), np.inf)
    S = np.sort(X, axis=0)
    mid = (S[1:] + S[:-1]) / 2.0
    mid[S[1:] == S[:-1]] = np.inf  # no cut between equal values
    mid.sort(axis=0)
    counts = np.isfinite(mid).sum(axis=0)
    k = int(counts.max())
    if k <= MAX_MIDPOINTS:
        return np.ascontiguousarray(mid[:k].T)
    out = np.full((f, MAX_MIDPOINTS), np.inf)
    for j in range(f):
        m = mid[: counts[j], j]
        if len(m) > MAX_MIDPOINTS:
            m = m[np.linspace(0, len(m) - 1, MAX_MIDPOINTS).round().astype(np.intp)]
        out[j, : len(m)] = m
    return out


def midpoint_cuts(X, y=None, n_classes=None) -> list[np.ndarray]:
    """The cuts of :func:`midpoint_cut_matrix`, one array per column."""
    return unpad_cuts(midpoint_cut_matrix(X))


def class_interval_cuts(X, y, n_classes: int, significance: float = DEFAULT_SIGNIFICANCE) -> list[np.ndarray]:
    """R5.2: the cut points of each column of ``X`` (n, f) from the intervals of the classes ``y`` (codes)."""
    return unpad_cuts(class_interval_cut_matrix(X, y, n_classes, significance))
