"""The simulation-only control object of a served simulated cell: what it offers.

``cellsup cell serve`` adds an object ``simulation`` to the address space, for
tests and training (provocations, faults, scene resets); a supervisor never
uses it. Its ``Sim(request)`` method takes one JSON request and answers JSON:

- ``{"op": "call", "name": NAME, "args": [...], "kwargs": {...}}``: one of ``SIM_CALLS``;
- ``{"op": "get" | "set", "name": NAME, "value": ...}``: one of ``SIM_ATTRIBUTES``;
- ``{"op": "setitem", "name": NAME, "key": K, "value": V}``: an item of a dict attribute;
- ``{"op": "plan", "args": [start, target, speed]}``: a move's increments;
- ``{"op": "restart", "seed": S}``: a fresh simulated cell from seed ``S``;
- ``{"op": "node-run", "phase": "open"}`` and ``{"op": "node-run", "phase": "label",
  "opened": ..., "operation": ..., "motion": ..., "target": ..., "provoked": [...]}``:
  the ground truth of one node run of a supervised plan, labelled by
  :mod:`cell.sim.node_truth` (the labeller of training episodes) on the served
  simulation, for a test or campaign harness;
- ``{"op": "episode", "operation": OP, "kinds": [...], "nominal_share": F}``: one
  labelled training episode (``cell.sim.episodes.run_episode``), its provocation
  drawn from the simulation's random stream as ``cellsup train`` draws it (or the
  one given as ``"provocation": {"kind", "params"}``, null for none); the answer
  holds the :class:`~cell.sim.episodes.Episode`'s fields.

``Hang(seconds)`` makes the server hold its answers (a controller not
answering); ``DropSubscriptions()`` and ``ExpireSessions()`` drop what a
network fault or a session timeout would.
"""
from __future__ import annotations

__all__ = ["SIM_CALLS", "SIM_ATTRIBUTES"]

#: What the control object may call on the simulated cell. Nothing else of it is reachable.
SIM_CALLS = ("reseed", "clear_faults", "reset", "present_part", "teleport", "step", "inject_fault",
             "clear_provocations", "arm_for_move", "discrete", "refill", "release", "ground_truth", "grasp",
             "put_on_wrist", "position", "supply")
#: What it may read and write.
SIM_ATTRIBUTES = ("sample_index", "contact_log", "feeder_stock", "feeder_part", "feeder_problem", "tool_on_wrist",
                  "grasped", "speed", "link_wait_s", "jig_present", "sim_time", "stops")
