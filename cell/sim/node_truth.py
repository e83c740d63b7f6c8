"""What really happened in one node run of a supervised plan, labelled from the simulation.

The supervised-run harness (``engine.supervisor.harness``) labels every node
run (each try of a node, recovery steps included) with the labeller and
vocabulary of the training episodes (:func:`cell.sim.labels.label_episode`):
:func:`open_node_run` notes what the labels need from the start of the run,
:func:`label_node_run` labels it when it has ended. Both work on the
simulation's own state (contacts, stops, faults, the part), so they run
where the simulation is: in the harness's process for an in-process cell, in
the server's for a cell served over OPC UA (its simulation-only control
object, :mod:`cell.opcua.control`), with the same results.

>>> from cell.sim import SimCell
>>> with SimCell(seed=0) as sim:
...     opened = open_node_run(sim)
...     labelled = label_node_run(sim, opened, operation="feed-part", motion=False, target=None, provoked=[])
>>> labelled["truth"]["label"], labelled["onsets"]
('normal', [])
"""
from __future__ import annotations

from typing import Any

import numpy as np

from .labels import label_episode

__all__ = ["open_node_run", "label_node_run"]


def open_node_run(sim: Any) -> dict:
    """What the labels of a node run need from its start: the simulated time, the robot's
    position, whether it holds the part, and how many stops the cell had noted."""
    return {"t0": float(sim.sim_time), "start": [float(x) for x in np.asarray(sim.position()[:3], dtype=float)],
            "holding": sim.grasped is not None, "first_stop": len(sim.stops)}


def label_node_run(sim: Any, opened: dict, *, operation: str, motion: bool, target: list | None,
                   provoked: list) -> dict:
    """The labels of the node run opened with :func:`open_node_run`, now ended.

    ``motion``: whether the node is one guarded move (labelled as a training episode
    is, from the interrupted motion and its hold: what the supervisor commands after
    the stop is a motion of its own); ``target`` its target pose; ``provoked``: the
    ``(Provocation, armed)`` pairs armed for it. Returns ``truth`` (what
    :func:`~cell.sim.labels.label_episode` gives), ``onsets`` (each provocation's onset
    sample), ``faults_active`` and ``sim_t1`` (the simulated time at the end).
    """
    stops = sim.stops[opened["first_stop"]:]
    stop = tuple(stops[0]) if stops else None
    prov = provoked[0][0] if provoked else None
    armed = provoked[0][1] if provoked else {}
    truth: dict[str, Any] = {"attributes": {"behavior": "normal"}, "label": "normal", "onset": None,
                             "contacts": []}
    if motion:
        end = np.asarray(target[:3] if target is not None else sim.position()[:3], dtype=float)
        kept = None
        if stop is not None:
            kept = (sim.sample_index, sim.contact_log)
            sim.sample_index, sim.contact_log = stop[0], sim.contact_log[:stop[1]]
        try:
            truth = label_episode(sim, operation, prov, end - np.asarray(opened["start"], dtype=float),
                                  holding=opened["holding"], other_moved=0.0, object_attrs=armed.get("object"))
        finally:
            if kept is not None:
                sim.sample_index, sim.contact_log = kept
    elif prov is not None:
        truth["attributes"] = {"behavior": "failure", "exception": prov.kind}
        truth["label"] = prov.kind.replace("-", "_")
    onsets = [truth["onset"] if p.is_object else (sim.slip_at if p.kind == "slippage" else 0) for p, _a in provoked]
    return {"truth": truth, "onsets": onsets, "faults_active": sorted(sim.faults.kinds),
            "sim_t1": float(sim.sim_time)}
