"""The supervisor's world model and plan state, kept as CLIPS facts.

The dispatcher owns three kinds of facts in the engine (templates of
``kb/rules/00-templates.clp``):

- ``world`` literals, e.g. ``(world (relation holding) (args robot-1 part-1))``:
  the plan's initial state, then updated with each operator's add and delete
  effects once discrete monitoring confirmed them;
- ``sensor`` readings, one fact per sensor, modified when a reading changes
  (readings come from the frame system: each read fires the slot's if-read
  demon, which asks the cell);
- ``plan-node`` facts with the lifecycle state of every node.

Rules read them (monitoring, diagnosis, recovery); Python reads them back
with :meth:`WorldModel.literals` and friends.
"""
from __future__ import annotations

import logging
from typing import Any, Iterable, Mapping

__all__ = ["WorldModel", "NODE_STATES", "UNSURE"]

log = logging.getLogger(__name__)

#: The world literal of a held part whose position in the fingers is in doubt (:meth:`WorldModel.mark_part_unsure`).
UNSURE = "part-position-unsure"

NODE_STATES = ("pending", "running", "succeeded", "failed", "recovered", "escalated")


def _bound(lit: tuple) -> bool:
    return all(not str(a).startswith("?") for a in lit)


class WorldModel:
    """World literals, sensor readings and plan-node states in one engine.

    >>> from engine.clips import Engine   # doctest: +SKIP
    """

    def __init__(self, engine: Any) -> None:
        self.engine = engine
        self._states: dict[str, str] = {}

    # -- world literals
    def literals(self) -> set[tuple]:
        return {(str(f["relation"]), *[str(a) for a in (f.get("args") or [])])
                for f in self.engine.facts("world")}

    def holds(self, lit: tuple) -> bool:
        if lit and lit[0] == "not":
            return tuple(lit[1:]) not in self.literals()
        return tuple(lit) in self.literals()

    def add(self, lits: Iterable[tuple]) -> None:
        have = self.literals()
        new = [("world", {"relation": l[0], "args": list(l[1:])}) for l in lits
               if l and l[0] != "not" and _bound(l) and tuple(l) not in have]
        if new:
            self.engine.assert_facts(new)

    def delete(self, lits: Iterable[tuple]) -> None:
        gone = {tuple(l) for l in lits if l and _bound(l)}
        idx = [f["__index"] for f in self.engine.facts("world")
               if (str(f["relation"]), *[str(a) for a in (f.get("args") or [])]) in gone]
        if idx:
            self.engine.retract(idx)

    def apply(self, add: Iterable[tuple], delete: Iterable[tuple]) -> None:
        """STRIPS update: delete list first, then add list.

        A robot is at one place: adding ``(at R P)`` also deletes R's other ``at``
        literals (a tool exchange takes the robot to the magazine from wherever it was).
        """
        add = list(add)
        delete = list(delete)
        # A part grasped anew or let go: where it sits in the fingers is no longer in doubt.
        regrasped = {l[2] for l in add + delete if len(l) == 3 and l[0] == "holding" and _bound(l)}
        if regrasped:
            delete += [l for l in self.literals() if l[0] == UNSURE and len(l) == 2 and l[1] in regrasped]
        moved = {l[1] for l in add if len(l) == 3 and l[0] == "at" and _bound(l)}
        if moved:
            places = {tuple(l) for l in add if len(l) == 3 and l[0] == "at"}
            delete = delete + [l for l in self.literals() if len(l) == 3 and l[0] == "at"
                                     and l[1] in moved and l not in places]
        self.delete(delete)
        self.add(add)

    # -- sensors
    def sync_sensors(self, readings: Mapping[str, str]) -> dict[str, tuple[str | None, str]]:
        """Mirror fresh readings; returns the ones that changed as ``{name: (old, new)}``."""
        eng = self.engine
        current = {str(f["name"]): f for f in eng.facts("sensor")}
        changed = {}
        for name, value in readings.items():
            value = str(value)
            f = current.get(name)
            if f is None:
                eng.assert_fact("sensor", name=name, value=value)
                changed[name] = (None, value)
            elif str(f.get("value")) != value:
                eng.modify(f["__index"], value=value)
                changed[name] = (str(f.get("value")), value)
        return changed

    def sensors(self) -> dict[str, str]:
        """The sensor readings, with ``part-position=unsure`` while a held part is marked
        (:meth:`mark_part_unsure`): a reading the supervisor derives, evidence for the
        causal links of ``kb/causal.yaml``."""
        out = {str(f["name"]): str(f.get("value")) for f in self.engine.facts("sensor")}
        if any(l[0] == UNSURE for l in self.literals()):
            out["part-position"] = "unsure"
        return out

    def mark_part_unsure(self) -> list[str]:
        """After a collision while a part is held that no part strategy put right: the part may
        sit out of place in the fingers (``(part-position-unsure PART)``) until it is let go or
        grasped anew. Returns the parts marked (none when nothing is held)."""
        parts = [l[2] for l in self.literals() if l[0] == "holding" and len(l) == 3]
        self.add([(UNSURE, p) for p in parts])
        return parts

    # -- plan nodes
    def load_plan(self, plan: Any, kb: Any) -> None:
        """The plan's initial state and its nodes (pending, at their operators' levels)."""
        self.add(plan.initial_state)
        for n in plan.walk():
            op = kb.operators.get(n.operator)
            self.add_node(n.id, n.operator, n.parent.id if n.parent else None, getattr(op, "level", 1) or 1)

    def add_node(self, node_id: str, operator: str, parent: str | None, level: int, state: str = "pending") -> None:
        self.engine.assert_fact("plan-node", id=node_id, operator=operator, parent=parent or "nil",
                                level=int(level), state=state)
        self._states[node_id] = state

    def set_state(self, node_id: str, state: str) -> None:
        if state not in NODE_STATES:
            raise ValueError(f"unknown plan-node state {state!r}; states: {', '.join(NODE_STATES)}")
        for f in self.engine.facts("plan-node"):
            if str(f["id"]) == node_id:
                if str(f.get("state")) != state:
                    self.engine.modify(f["__index"], state=state)
                break
        self._states[node_id] = state

    def state(self, node_id: str) -> str | None:
        for f in self.engine.facts("plan-node"):
            if str(f["id"]) == node_id:
                return str(f.get("state"))
        return None

    def states(self) -> dict[str, str]:
        return {str(f["id"]): str(f.get("state")) for f in self.engine.facts("plan-node")}

    # -- runs
    RUN_TEMPLATES = ("world", "sensor", "plan-node", "condition", "monitor-request", "deviation",
                     "diagnosis", "classification", "feature", "recovery-proposal")

    def reset(self) -> None:
        """Forget the previous run: world, sensors, plan nodes and every episode's conclusions."""
        idx = [f["__index"] for t in self.RUN_TEMPLATES for f in self.engine.facts(t)]
        if idx:
            self.engine.retract(idx)
        self._states.clear()

    # -- episode bookkeeping
    def clear_episode(self, episodes: Iterable[str], node_id: str | None = None) -> None:
        """Retract what rules concluded about handled episodes (and the node's deviations)."""
        eps = {str(e) for e in episodes}
        idx = []
        for t in ("deviation", "diagnosis", "classification", "feature", "recovery-proposal"):
            for f in self.engine.facts(t):
                if str(f.get("episode")) in eps or (t == "deviation" and node_id is not None
                                                   and str(f.get("node")) == node_id):
                    idx.append(f["__index"])
        if idx:
            self.engine.retract(idx)

    def follow_gripper(self, sensors: Mapping[str, str]) -> list[tuple]:
        """After a diagnosis, the model follows the discrete sensors (paper II-3: the diagnosis
        "updates the internal model"): a gripper that is not clamping holds nothing. Returns
        the ``holding`` literals removed."""
        if sensors.get("gripper-state") not in ("open", "closed"):
            return []
        held = [l for l in self.literals() if l[0] == "holding"]
        if held:
            self.delete(held + [l for l in self.literals() if l[0] == UNSURE])
            self.add([("gripper-empty", l[1]) for l in held if len(l) > 1])
        return held
