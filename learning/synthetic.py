"""Synthetic force/torque traces with known classes, for checks and benchmarks.

Not a model of a real cell: a generator of traces that look like the UCI
ones (15 samples × 6 channels, a nominal level plus noise) with one class
signature each, so learners can be checked on data other than LP1/LP4 and
at sizes the real data does not reach (100,000 examples).

Classes and signatures (the onset sample and the amplitudes vary per example):

- ``normal``: the nominal level (Fz ≈ 60, the rest ≈ 0) plus noise;
- ``collision``: a step in Fx and Ty from the onset on;
- ``fr_collision``: a step in Fy and Tx from the onset on;
- ``obstruction``: Fz falls (the arm pushes against something) as a ramp from the onset.

``label_noise`` relabels that fraction of examples at random.

>>> traces, labels = make_traces(8, seed=1)
>>> traces.shape, sorted(set(labels)) <= list(CLASSES)
((8, 15, 6), True)
"""
from __future__ import annotations

import numpy as np

__all__ = ["CLASSES", "make_traces"]

CLASSES = ("normal", "collision", "fr_collision", "obstruction")


def make_traces(n: int, seed: int = 0, noise: float = 3.0, label_noise: float = 0.05, T: int = 15,
                classes=CLASSES) -> tuple[np.ndarray, np.ndarray]:
    """``n`` traces (n, T, 6) and their labels (n,), reproducible from ``seed``."""
    rng = np.random.default_rng(seed)
    k = len(classes)
    y = rng.integers(0, k, size=n)
    X = rng.normal(0.0, noise, size=(n, T, 6))
    X[:, :, 2] += 60.0
    onset = rng.integers(2, T - 3, size=n)
    t = np.arange(T)[None, :]
    after = (t >= onset[:, None]).astype(np.float64)
    ramp = np.clip(t - onset[:, None], 0, None).astype(np.float64)
    amp = rng.uniform(0.5, 1.5, size=n)
    sign = rng.choice([-1.0, 1.0], size=n)
    name = np.asarray(classes)[y]
    col = name == "collision"
    X[col, :, 0] += (sign * amp * 40.0)[col, None] * after[col]
    X[col, :, 4] += (amp * 25.0)[col, None] * after[col]
    fr = name == "fr_collision"
    X[fr, :, 1] += (sign * amp * 40.0)[fr, None] * after[fr]
    X[fr, :, 3] += (amp * 25.0)[fr, None] * after[fr]
    ob = name == "obstruction"
    X[ob, :, 2] -= (amp * 8.0)[ob, None] * ramp[ob]
    flip = rng.random(n) < label_noise
    y = np.where(flip, rng.integers(0, k, size=n), y)
    return X, np.asarray(classes)[y]
