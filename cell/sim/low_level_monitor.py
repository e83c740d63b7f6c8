"""The low-level monitor (LLM) of the simulated cell (paper §V-A): the F/T watch beside the controller.

It samples the force/torque sensor during every move of the operational
server, evaluates the conditions and the profile its client asked for on
every sample, and tells the server to interrupt the move on a deviation.
Services (``request(SERVICE, **params)``):

``DEFINE_CONDITION(name, channel, op, threshold, relative=True)``
    ``channel`` is one of Fx Fy Fz Tx Ty Tz, ``force`` / ``torque`` (vector
    norms) or ``any_force`` / ``any_torque`` (the largest channel); ``op`` is
    ``>``, ``<`` or ``abs>``; ``relative`` compares against the first sample of
    the move (the sensor is tared at the start of every move).
``DEFINE_PROFILE(name, low, high)``
    A nominal band: ``low`` and ``high`` are arrays of shape (T, 6) in N and
    N·m, indexed by the sample number of the move (sample 0 is the first
    sample after the move starts; past T the last row applies). This is the
    shape of :class:`learning.band.NominalBand` arrays; plain arrays are
    accepted so the cell does not depend on ``learning``. NaN in a bound
    means "not checked".
``START_EVALUATION(name)`` / ``STOP_EVALUATION(name)``
    Evaluate a condition on every sample; when it holds, the move stops.
``MONITOR_PROFILE(name)`` (``name=None`` stops profile monitoring)
    Check every sample against the band; a sample outside stops the move.
``CONSULT_SENSOR(sensor)``
    ``ft`` (the last sample; raises :class:`~cell.errors.SensorFault` when the
    signal is bad), ``ft-signal`` (ok, dropout, frozen, saturated, nan), or a
    discrete sensor of §V-A (``gripper-state``, ``part-in-feeder`` ...).
``GET_BEHAVIOR()``
    The trace of the last action (T, 6), its deviation, the signal health.

A built-in condition ``collision-guard`` (any force channel more than 30 N
from the tare) is defined and evaluated from the start, as a safety net when
no learned band has been given.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from kb.model import CHANNELS

from ..errors import SensorFault
from ..link import RequestServer
from .sensors import FT_LIMIT

__all__ = ["LowLevelMonitor", "Condition"]

log = logging.getLogger(__name__)

_SPECIAL = ("force", "torque", "any_force", "any_torque")
GUARD = "collision-guard"


@dataclass(frozen=True)
class Condition:
    name: str
    channel: str
    op: str
    threshold: float
    relative: bool = True

    def value(self, sample: np.ndarray, tare: np.ndarray) -> float:
        s = sample - tare if self.relative else sample
        if self.channel in CHANNELS:
            return float(s[CHANNELS.index(self.channel)])
        if self.channel == "force":
            return float(np.linalg.norm(s[:3]))
        if self.channel == "torque":
            return float(np.linalg.norm(s[3:]))
        if self.channel == "any_force":
            return float(np.max(np.abs(s[:3])))
        return float(np.max(np.abs(s[3:])))

    def holds(self, sample: np.ndarray, tare: np.ndarray) -> bool:
        v = self.value(sample, tare)
        if self.op == ">":
            return v > self.threshold
        if self.op == "<":
            return v < self.threshold
        return abs(v) > self.threshold


class LowLevelMonitor(RequestServer):
    """The LLM server of one :class:`~cell.sim.scene.SimCell`."""

    name = "low_level_monitor"

    def __init__(self, sim) -> None:
        super().__init__()
        self.sim = sim
        self.conditions: dict[str, Condition] = {}
        self.profiles: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self.reset()

    def _wait(self, seconds: float) -> None:
        # a simulated controller's late or missing answer costs simulated time, not wall time
        self.sim.link_wait_s += float(seconds)

    def reset(self) -> None:
        """Forget the last action; keep definitions; re-arm the collision guard."""
        self.conditions.setdefault(GUARD, Condition(GUARD, "any_force", ">", 30.0))
        self.evaluating: set[str] = {GUARD}
        self.profile: str | None = None
        self.trace: list[np.ndarray] = []
        self.deviation: dict | None = None
        self.health = "ok"
        self._tare: np.ndarray | None = None
        self._action_sample = 0
        self._same = 0
        self._zeros = 0
        self.last_sample: np.ndarray | None = None
        self.deviation_sample: int | None = None

    # -- services -----------------------------------------------------------------
    def svc_define_condition(self, name: str, channel: str, op: str, threshold: float, relative: bool = True) -> dict:
        if channel not in CHANNELS + _SPECIAL:
            raise ValueError(f"unknown channel '{channel}' (known: {', '.join(CHANNELS + _SPECIAL)})")
        if op not in (">", "<", "abs>"):
            raise ValueError(f"unknown operator '{op}' (>, <, abs>)")
        self.conditions[name] = Condition(name, channel, op, float(threshold), bool(relative))
        return {"value": name}

    def svc_define_profile(self, name: str, low, high) -> dict:
        lo = np.asarray(low, dtype=float)
        hi = np.asarray(high, dtype=float)
        if lo.ndim != 2 or lo.shape[1] != 6 or lo.shape != hi.shape:
            raise ValueError(f"a profile needs low and high of shape (T, 6), got {lo.shape} and {hi.shape}")
        self.profiles[name] = (lo, hi)
        return {"value": name, "samples": int(lo.shape[0])}

    def svc_start_evaluation(self, name: str) -> dict:
        if name not in self.conditions:
            raise KeyError(f"no condition '{name}' (DEFINE_CONDITION first)")
        self.evaluating.add(name)
        return {"value": sorted(self.evaluating)}

    def svc_stop_evaluation(self, name: str) -> dict:
        self.evaluating.discard(name)
        return {"value": sorted(self.evaluating)}

    def svc_monitor_profile(self, name: str | None = None) -> dict:
        if name is not None and name not in self.profiles:
            raise KeyError(f"no profile '{name}' (DEFINE_PROFILE first)")
        self.profile = name
        return {"value": name}

    def svc_consult_sensor(self, sensor: str, device: str | None = None) -> dict:
        if sensor == "ft-signal":
            return {"value": self.health}
        if sensor == "ft":
            if self.last_sample is None:
                self.sim.contacts(-1)
                sample = self._read()
                self._health(sample)
            else:
                sample = self.last_sample
            if self.health != "ok":
                raise SensorFault(f"force/torque signal {self.health}", fault=f"ft-{self.health}",
                                  server=self.name, service="CONSULT_SENSOR")
            return {"value": [float(v) for v in sample]}
        if sensor == "controller":
            return {"value": self.sim.server.last_status}
        return {"value": self.sim.discrete(sensor, device)}

    def svc_get_behavior(self) -> dict:
        trace = np.array(self.trace, dtype=float).reshape(-1, 6)
        return {"trace": trace.tolist(), "samples": int(trace.shape[0]), "deviation": self.deviation,
                "deviation_sample": self.deviation_sample, "ft_signal": self.health}

    # -- used by the operational server -------------------------------------------
    def begin_action(self) -> None:
        self.trace = []
        self.deviation = None
        self.deviation_sample = None
        self._tare = None
        self._action_sample = 0

    def _read(self) -> np.ndarray:
        sample = self.sim.read_ft()
        i = self._action_sample
        f = self.sim.faults.kinds
        for kind in ("ft-dropout", "ft-frozen", "ft-saturated", "ft-nan"):
            params = f.get(kind)
            if params is None or i < int(params.get("from_sample", 0)):
                continue
            if kind == "ft-dropout":
                sample = np.zeros(6)
            elif kind == "ft-frozen":
                sample = self.last_sample.copy() if self.last_sample is not None else sample
            elif kind == "ft-saturated":
                sample = np.where(np.arange(6) == CHANNELS.index(params.get("channel", "Fz")),
                                  np.sign(params.get("sign", 1.0)) * FT_LIMIT, sample)
            else:
                sample = np.full(6, np.nan)
        return sample

    def _health(self, sample: np.ndarray) -> str:
        if np.isnan(sample).any():
            self.health = "nan"
        elif np.any(np.abs(sample) >= FT_LIMIT):
            self.health = "saturated"
        else:
            self._zeros = self._zeros + 1 if not np.any(sample) else 0
            same = self.last_sample is not None and np.array_equal(sample, self.last_sample)
            self._same = self._same + 1 if same else 0
            if self._zeros >= 2:
                self.health = "dropout"
            elif self._same >= 3:
                self.health = "frozen"
            else:
                self.health = "ok"
        return self.health

    def sample(self, evaluate: bool = True) -> dict | None:
        """Take one sample; when ``evaluate``, return a deviation (dict) or ``None``."""
        sample = self._read()
        health = self._health(sample)
        self.last_sample = sample
        i = self._action_sample
        self._action_sample += 1
        self.trace.append(sample)
        if self._tare is None and health == "ok":
            self._tare = sample.copy()
        if not evaluate or self.deviation is not None:
            return None
        dev = None
        if health != "ok":
            dev = {"kind": "signal", "name": f"ft-{health}", "sample": i, "channel": None,
                   "value": None, "low": None, "high": None, "amount": None}
        else:
            for name in sorted(self.evaluating):
                cond = self.conditions[name]
                if cond.holds(sample, self._tare):
                    v = cond.value(sample, self._tare)
                    dev = {"kind": "condition", "name": name, "sample": i, "channel": cond.channel,
                           "value": v, "low": None, "high": cond.threshold, "amount": abs(v) - cond.threshold}
                    break
            if dev is None and self.profile is not None:
                dev = self._check_profile(i, sample)
        if dev is not None:
            self.deviation = dev
            self.deviation_sample = i
            log.debug("deviation at sample %d: %s", i, dev)
        return dev

    def _check_profile(self, i: int, sample: np.ndarray) -> dict | None:
        lo, hi = self.profiles[self.profile]
        row = min(i, lo.shape[0] - 1)
        worst = None
        for c in range(6):
            low, high, v = lo[row, c], hi[row, c], sample[c]
            amount = 0.0
            if not math.isnan(low) and v < low:
                amount = low - v
            elif not math.isnan(high) and v > high:
                amount = v - high
            if amount > 0 and (worst is None or amount > worst["amount"]):
                worst = {"kind": "profile", "name": self.profile, "sample": i, "channel": CHANNELS[c],
                         "value": float(v), "low": float(low), "high": float(high), "amount": float(amount)}
        return worst

    def condition_holds(self, name: str) -> bool:
        cond = self.conditions.get(name)
        if cond is None:
            raise KeyError(f"no condition '{name}'")
        if self.last_sample is None or self._tare is None or self.health != "ok":
            return False
        return cond.holds(self.last_sample, self._tare)
