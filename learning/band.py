"""The nominal behaviour model of an operation (§IV-D): a band around the average trace.

From the traces of nominal training runs, :class:`NominalBand` keeps, per
sample and channel, the mean and standard deviation and the band
``mean ± k·std``. A new trace, or one new sample while the move runs, is
checked against it: each :class:`Breach` says which channel left the band,
at which sample, and by how much.

The paper takes the band as mean ± one standard deviation. Checked sample by
sample over 6 channels, k = 1 flags nearly every nominal run (a Gaussian
sample is outside ±1σ a third of the time), so the default here is
``k = 3`` (outside ±3σ 0.3 % of the time per sample). Pass ``k=1`` for the
paper's band.

A channel that does not vary in the nominal runs (a torque that stays 0)
would give a zero-width band that any noise breaches; the standard deviation
is therefore floored at ``max(min_std, rel_floor × that channel's spread over
all runs and samples)``. The default ``min_std = 0.5`` is half a count of an
integer-valued F/T sensor such as the one of the UCI data.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> nominal = rng.normal(0, 1, size=(30, 15, 6)); nominal[:, :, 2] += 60
>>> band = NominalBand.fit(nominal)
>>> trace = nominal[0].copy(); trace[9, 2] = 90.0          # Fz jumps at sample 9
>>> [(b.channel, b.sample) for b in band.check(trace)]
[('Fz', 9)]
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from kb.model import CHANNELS

__all__ = ["Breach", "NominalBand"]

DEFAULT_K = 3.0
DEFAULT_MIN_STD = 0.5
DEFAULT_REL_FLOOR = 0.05


@dataclass(frozen=True)
class Breach:
    """One sample of one channel outside the band.

    ``amount`` is signed: ``value − high`` above the band, ``value − low``
    (negative) below it.
    """

    channel: str
    sample: int
    value: float
    low: float
    high: float
    amount: float

    def as_dict(self) -> dict:
        return asdict(self)


class NominalBand:
    """Band ``mean ± k·std`` per sample and channel; build it with :meth:`fit`."""

    def __init__(self, mean, std, k: float = DEFAULT_K, channels=CHANNELS, n_runs: int = 0) -> None:
        self.mean = np.asarray(mean, dtype=np.float64)
        self.std = np.asarray(std, dtype=np.float64)
        if self.mean.shape != self.std.shape or self.mean.ndim != 2:
            raise ValueError("mean and std must both have shape (T, channels)")
        self.k = float(k)
        self.channels = tuple(channels)
        self.n_runs = int(n_runs)
        self.low = self.mean - self.k * self.std
        self.high = self.mean + self.k * self.std
        # The per-sample check compares a handful of floats: plain Python on
        # rows of (low, high) pairs does it in a fraction of numpy's call cost.
        self._rows = [list(zip(lo, hi)) for lo, hi in zip(self.low.tolist(), self.high.tolist())]

    @classmethod
    def fit(cls, traces, k: float = DEFAULT_K, min_std: float = DEFAULT_MIN_STD,
            rel_floor: float = DEFAULT_REL_FLOOR, channels=CHANNELS) -> "NominalBand":
        """Band from nominal ``traces`` of shape ``(runs, T, channels)`` (at least 2 runs)."""
        X = np.asarray(traces, dtype=np.float64)
        if X.ndim != 3 or X.shape[0] < 2:
            raise ValueError(f"need at least 2 nominal traces of shape (T, channels), got {X.shape}")
        if not np.all(np.isfinite(X)):
            raise ValueError("nominal traces hold NaN or infinite values")
        mean = X.mean(axis=0)
        std = X.std(axis=0, ddof=1)
        floor = np.maximum(min_std, rel_floor * X.reshape(-1, X.shape[2]).std(axis=0))
        return cls(mean, np.maximum(std, floor[None, :]), k, channels, X.shape[0])

    def check_sample(self, i: int, sample) -> Breach | None:
        """The worst breach of sample ``i`` (a vector of the channels), or None inside the band.

        "Worst" is the largest excursion in standard deviations.
        """
        if type(sample) is np.ndarray and sample.ndim == 1:
            values = sample.tolist()
        else:
            values = np.asarray(sample, dtype=np.float64).reshape(-1).tolist()
        row = self._rows[i]
        if len(values) == len(row):
            for v, (lo_v, hi_v) in zip(values, row):
                if v < lo_v or v > hi_v:
                    break
            else:
                return None           # inside the band (a NaN compares inside, as below)
        s = np.asarray(values, dtype=np.float64)
        lo, hi = self.low[i], self.high[i]
        over = np.where(s > hi, s - hi, np.where(s < lo, s - lo, 0.0))
        if not np.any(over):
            return None
        c = int(np.argmax(np.abs(over) / self.std[i]))
        return Breach(self.channels[c], int(i), float(s[c]), float(lo[c]), float(hi[c]), float(over[c]))

    def check(self, trace) -> list[Breach]:
        """Every sample/channel of ``trace`` (``(T, channels)``) outside the band, in time order."""
        x = np.asarray(trace, dtype=np.float64)
        if x.shape != self.mean.shape:
            raise ValueError(f"trace has shape {x.shape}, the band {self.mean.shape}")
        over = np.where(x > self.high, x - self.high, np.where(x < self.low, x - self.low, 0.0))
        out = []
        for i, c in zip(*np.nonzero(over)):
            out.append(Breach(self.channels[c], int(i), float(x[i, c]), float(self.low[i, c]),
                              float(self.high[i, c]), float(over[i, c])))
        return out

    def to_dict(self) -> dict:
        """Plain data (lists) for YAML/JSON; :meth:`from_dict` reads it back."""
        return {"k": self.k, "channels": list(self.channels), "n_runs": self.n_runs,
                "mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "NominalBand":
        return cls(d["mean"], d["std"], d.get("k", DEFAULT_K), d.get("channels", CHANNELS), d.get("n_runs", 0))
