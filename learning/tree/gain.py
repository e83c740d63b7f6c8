"""R3, choosing the test: entropies and the ID3 information gain of multiway and binary splits.

The gains are computed for all features of a node at once from their
contingency tables (features × qualitative values × classes).
"""
from __future__ import annotations

import numpy as np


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

