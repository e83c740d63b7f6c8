"""A simulated cell served over OPC UA (``cellsup cell serve``), as the harness sees it.

``cellsup run PLAN --cell opc.tcp://...`` supervises through an
:class:`~cell.opcua.OpcuaLink`: the frames are bound to the server's nodes,
and the supervisor works exactly as with the in-process cell. The harness
(provocations, faults, scene resets between runs) reaches the simulation
through the server's separate, simulation-only control object, with the same
calls it makes on an in-process :class:`cell.sim.SimCell`; so the same plan,
seed and provocations give the same journal either way. The ground truth of
each node run is labelled there too, in the server, by the same labeller
(:mod:`cell.sim.node_truth`): the journal's truth table is the same as well.

>>> RemoteSim.__name__
'RemoteSim'
"""
from __future__ import annotations

import logging
from dataclasses import fields
from typing import Any

__all__ = ["RemoteCell", "RemoteSim"]

log = logging.getLogger(__name__)


class _RemoteDict(dict):
    """A copy of a dict attribute of the simulation; item writes go back to it."""

    def __init__(self, sim: "RemoteSim", name: str, value: dict) -> None:
        super().__init__(value)
        self._sim, self._name = sim, name

    def __setitem__(self, key, value) -> None:
        super().__setitem__(key, value)
        self._sim._request({"op": "setitem", "name": self._name, "key": key, "value": value})


class _RemotePlanner:
    def __init__(self, sim: "RemoteSim") -> None:
        self._sim = sim

    def plan(self, start, target, speed=None):
        return self._sim._request({"op": "plan", "args": [list(start), list(target), speed]})


def _provocation(value: Any) -> Any:
    """A :class:`cell.sim.faults.Provocation` as the control object rebuilds it."""
    if hasattr(value, "__dataclass_fields__") and hasattr(value, "kind"):
        params = {f.name: getattr(value, f.name) for f in fields(value)
                  if f.name not in ("kind", "params") and getattr(value, f.name) is not None}
        params.update(value.params)
        return {"kind": value.kind, "params": params}
    return value


class RemoteSim:
    """The simulated cell behind a server's control object, with the attributes and
    calls the harness uses on a :class:`cell.sim.SimCell`."""

    def __init__(self, link: Any) -> None:
        object.__setattr__(self, "_link", link)
        object.__setattr__(self, "server", _RemotePlanner(self))

    def _request(self, request: dict) -> Any:
        return self._link.simulation(request)

    def __getattr__(self, name: str) -> Any:
        from cell.opcua.control import SIM_ATTRIBUTES, SIM_CALLS

        if name in SIM_CALLS:
            def call(*args: Any, **kwargs: Any) -> Any:
                args = tuple(_provocation(a) for a in args)
                return self._request({"op": "call", "name": name, "args": list(args), "kwargs": kwargs})
            return call
        if name in SIM_ATTRIBUTES:
            value = self._request({"op": "get", "name": name})
            return _RemoteDict(self, name, value) if isinstance(value, dict) else value
        raise AttributeError(f"the simulation's control object offers no {name!r}")

    def __setattr__(self, name: str, value: Any) -> None:
        self._request({"op": "set", "name": name, "value": value})

    def open_node_run(self) -> dict:
        """:func:`cell.sim.node_truth.open_node_run`, in the server, on its simulation."""
        return self._request({"op": "node-run", "phase": "open"})

    def label_node_run(self, opened: dict, *, operation: str, motion: bool, target: Any, provoked: list) -> dict:
        """:func:`cell.sim.node_truth.label_node_run`, in the server, on its simulation."""
        return self._request({"op": "node-run", "phase": "label", "opened": opened, "operation": operation,
                              "motion": bool(motion),
                              "target": None if target is None else [float(x) for x in target],
                              "provoked": [[_provocation(p), armed] for p, armed in provoked]})

    def episode(self, operation: str, *, kinds: list[str] | None, nominal_share: float) -> dict:
        """One labelled training episode of ``operation``, drawn and run by the server (as
        ``cellsup train`` does in process): the fields of a :class:`cell.sim.episodes.Episode`
        (``Episode(**fields)``), trace and window as arrays."""
        return self._episode({"op": "episode", "operation": operation, "kinds": list(kinds) if kinds else None,
                              "nominal_share": float(nominal_share)})

    def run_episode(self, operation: str, provocation: Any = None) -> dict:
        """``cell.sim.episodes.run_episode`` of ``operation`` with ``provocation`` (a
        :class:`cell.sim.faults.Provocation` or None), run by the server: the episode's fields
        as :meth:`episode` gives them."""
        return self._episode({"op": "episode", "operation": operation,
                              "provocation": None if provocation is None else _provocation(provocation)})

    def _episode(self, request: dict) -> dict:
        import numpy as np

        got = self._request(request)
        got["trace"] = np.asarray(got["trace"], dtype=float).reshape(-1, 6)
        got["window"] = np.asarray(got["window"], dtype=float).reshape(-1, 6)
        return got

    def __enter__(self) -> "RemoteSim":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """The server owns the simulation: nothing to close here."""


class RemoteCell:
    """What :class:`~engine.supervisor.harness.SimHarness` needs of a served cell:
    ``sim(seed)`` (a fresh simulation from ``seed``, through the control object) and
    ``bind(frames)`` (the frames bound to the link).

    A server without the control object is a real cell: ``simulated`` is then False,
    and the harness's scene work does nothing (the cell is as its operators left it)."""

    def __init__(self, link: Any) -> None:
        self.link = link
        self.simulated = link.has_simulation()

    def sim(self, seed: int) -> Any:
        if not self.simulated:
            log.info("%s has no simulation control object: a real cell, no scene resets", self.link.endpoint)
            return _RealCell(self.link)
        self.link.simulation({"op": "restart", "seed": int(seed)})
        return _ClosingSim(self.link)

    def bind(self, frames: Any) -> None:
        self.link.bind(frames)


class _ClosingSim(RemoteSim):
    """A RemoteSim whose ``close`` closes the link (the harness closes its cell when done)."""

    def close(self) -> None:
        self._link.close()


class _RealCell:
    """The harness's scene work on a real cell: nothing to reset, arm or inject (its
    provocations and faults are refused before the run starts)."""

    feeder_stock: dict = {}
    feeder_part: dict = {}
    tool_on_wrist = None

    def __init__(self, link: Any) -> None:
        object.__setattr__(self, "_link", link)

    def __getattr__(self, name: str) -> Any:
        return lambda *args, **kwargs: None

    def __setattr__(self, name: str, value: Any) -> None:
        pass

    def close(self) -> None:
        self._link.close()
