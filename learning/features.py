"""Features of force/torque traces, closer to how people read a force profile (§IV-A-1, §V-B-2).

A trace is ``T`` samples × 6 channels (``Fx Fy Fz Tx Ty Tz``). Per channel the
:class:`FeatureExtractor` computes

- ``mean_<ch>_<i>of<n>``: the average over each of ``n_windows`` equal
  sub-intervals (``mean_Fz_2of3`` is the mean of ``Fz`` over the middle third);
- ``slope_<ch>``: the least-squares slope over the whole trace (per sample);
- ``slope_<ch>_<i>of<n>``: the least-squares slope in each sub-interval
  (``window_slopes=True``);
- ``mono_<ch>``: monotonicity, ``(#up steps − #down steps) / (T − 1)``, in [−1, 1].

The paper reduces each 15-value profile to 7 features (3 averages, 3 slopes
and the monotonicity); ``FeatureExtractor(window_slopes=True, slopes=False)``
gives exactly that set. The default (3 means, whole slope, monotonicity: 5
per channel, 30 features) is the set of the reference figures in the UCI data
README, and measured as accurate on LP1/LP4 (see ``bench/bench_learning.py``).

Everything is vectorised over examples: ``transform`` of 100,000 traces is a
handful of numpy reductions.

>>> import numpy as np
>>> fx = FeatureExtractor()
>>> t = np.zeros((1, 15, 6)); t[0, :, 2] = np.arange(15)   # Fz ramps up by 1 per sample
>>> X = fx.transform(t)
>>> f = {name: float(v) for name, v in zip(fx.names_, X[0])}
>>> f["slope_Fz"], f["mean_Fz_2of3"], f["mono_Fz"], f["mono_Fx"]
(1.0, 7.0, 1.0, 0.0)
"""
from __future__ import annotations

import numpy as np

from kb.model import CHANNELS

__all__ = ["FeatureExtractor"]


def _ls_slope(seg: np.ndarray) -> np.ndarray:
    """Least-squares slope along axis 1 of (n, L, c) -> (n, c); 0 for a single sample."""
    L = seg.shape[1]
    if L < 2:
        return np.zeros((seg.shape[0], seg.shape[2]))
    t = np.arange(L, dtype=np.float64) - (L - 1) / 2.0
    return np.einsum("t,ntc->nc", t, seg) / float(np.dot(t, t))


class FeatureExtractor:
    """Turns traces ``(n, T, 6)`` into feature vectors ``(n, f)`` with readable names.

    Parameters
    ----------
    n_windows : number of equal sub-intervals for the means (and window slopes).
    slopes : include the whole-trace slope per channel.
    monotonicity : include the monotonicity per channel.
    window_slopes : include a slope per sub-interval per channel.
    channels : channel names, in the order of the last axis.
    """

    def __init__(self, n_windows: int = 3, slopes: bool = True, monotonicity: bool = True,
                 window_slopes: bool = False, channels=CHANNELS) -> None:
        if n_windows < 1:
            raise ValueError("n_windows must be >= 1")
        self.n_windows = int(n_windows)
        self.slopes = bool(slopes)
        self.monotonicity = bool(monotonicity)
        self.window_slopes = bool(window_slopes)
        self.channels = tuple(channels)
        self.names_ = self.feature_names()

    def get_params(self) -> dict:
        return {"n_windows": self.n_windows, "slopes": self.slopes, "monotonicity": self.monotonicity,
                "window_slopes": self.window_slopes}

    def feature_names(self) -> list[str]:
        """Names of the features, in the column order of :meth:`transform`."""
        n = self.n_windows
        names: list[str] = []
        for ch in self.channels:
            names += [f"mean_{ch}_{i + 1}of{n}" for i in range(n)]
            if self.window_slopes:
                names += [f"slope_{ch}_{i + 1}of{n}" for i in range(n)]
            if self.slopes:
                names.append(f"slope_{ch}")
            if self.monotonicity:
                names.append(f"mono_{ch}")
        return names

    def transform(self, traces) -> np.ndarray:
        """Feature matrix of ``traces`` (``(n, T, c)``, or one trace ``(T, c)``)."""
        X = np.asarray(traces, dtype=np.float64)
        if X.ndim == 2:
            X = X[None]
        if X.ndim != 3 or X.shape[2] != len(self.channels):
            raise ValueError(f"traces must have shape (n, T, {len(self.channels)}), got {X.shape}")
        n, T, c = X.shape
        if T < self.n_windows:
            raise ValueError(f"a trace of {T} samples cannot be split into {self.n_windows} windows")
        bounds = np.linspace(0, T, self.n_windows + 1).round().astype(int)
        means = np.stack([X[:, a:b].mean(axis=1) for a, b in zip(bounds[:-1], bounds[1:])], axis=2)  # (n,c,w)
        blocks = [means]
        if self.window_slopes:
            blocks.append(np.stack([_ls_slope(X[:, a:b]) for a, b in zip(bounds[:-1], bounds[1:])], axis=2))
        if self.slopes:
            blocks.append(_ls_slope(X)[:, :, None])
        if self.monotonicity:
            d = np.sign(np.diff(X, axis=1))
            blocks.append((d.sum(axis=1) / max(T - 1, 1))[:, :, None])
        # (n, c, per-channel features) -> channel-major columns, matching feature_names()
        return np.concatenate(blocks, axis=2).reshape(n, -1)
