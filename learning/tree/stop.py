"""R1.2, the irrelevance stop rule: the chi-square test of independence of a test's contingency table."""
from __future__ import annotations

import numpy as np
from scipy.special import chdtrc


def independence_p_value(table: np.ndarray) -> float:
    """p-value of the chi-square test of independence of a contingency table (1.0 if degenerate)."""
    rows, cols = table.sum(axis=1), table.sum(axis=0)
    keep_r, keep_c = rows > 0, cols > 0
    if keep_r.all() and keep_c.all():  # the usual case: no copy, the same sums
        t = table
    else:
        t = table[keep_r][:, keep_c]
        rows, cols = t.sum(axis=1), t.sum(axis=0)
    if t.shape[0] < 2 or t.shape[1] < 2:
        return 1.0
    n = t.sum()
    expected = rows[:, None] * cols[None, :] / n
    stat = float(((t - expected) ** 2 / expected).sum())
    dof = (t.shape[0] - 1) * (t.shape[1] - 1)
    return float(chdtrc(dof, stat))

