"""R5.1, "blind" discretisation: Sturges equal-width intervals; and cuts at the midpoints between values.

R5.1 (:func:`equal_width_cuts`) makes ``sturges(N) = 1 + ceil(log2 N)``
intervals of equal width between the smallest and largest value (the same
count as ``numpy.histogram(bins="sturges")``), whatever the classes.
"""
from __future__ import annotations

import numpy as np

from learning.discretize.values import sturges, unpad_cuts


def equal_width_cuts(X, y=None, n_classes=None) -> list[np.ndarray]:
    """R5.1: ``sturges(N) − 1`` equally spaced cuts per column of ``X`` (n, f)."""
    return unpad_cuts(equal_width_cut_matrix(X))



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

