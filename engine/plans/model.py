"""The plan model: a tree of STRIPS-operator nodes (:class:`PlanNode`) in a :class:`Plan`, and grounding."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Mapping

__all__ = ["Literal", "PlanNode", "Plan", "ground"]

Literal = tuple  # ("holding", "robot-1", "part-1"): relation then arguments


@dataclass
class PlanNode:
    """One operator node of an executable plan.

    ``group`` is the index of the concurrent group the node belongs to within
    its parent's children (nodes that share a group run concurrently; every
    sequential child has a group of its own).
    """

    id: str
    operator: str
    operands: dict[str, str] = field(default_factory=dict)
    resources: list[str] = field(default_factory=list)
    intended_effects: list[Literal] = field(default_factory=list)
    children: list["PlanNode"] = field(default_factory=list)
    description: str = ""
    max_retries: int | None = None
    speed: float | None = None   # speed factor of the node's motion (1.0 = nominal)
    parent: "PlanNode | None" = field(default=None, repr=False, compare=False)
    group: int = 0
    level: int = 0  # depth in the plan: 0 = root
    line: int | None = None

    @property
    def is_primitive(self) -> bool:
        return not self.children

    def walk(self) -> Iterator["PlanNode"]:
        """This node and its descendants, depth first, in plan order."""
        yield self
        for child in self.children:
            yield from child.walk()

    def stages(self) -> list[list["PlanNode"]]:
        """The children as a sequence of stages; each stage runs concurrently."""
        out: list[list[PlanNode]] = []
        for child in self.children:
            if out and out[-1][0].group == child.group:
                out[-1].append(child)
            else:
                out.append([child])
        return out

    def ancestors(self) -> list["PlanNode"]:
        """Parent first, root last."""
        out, node = [], self.parent
        while node is not None:
            out.append(node)
            node = node.parent
        return out


@dataclass
class Plan:
    """A loaded plan: its name, root node and where it came from."""

    name: str
    root: PlanNode
    description: str = ""
    cell: str = ""
    path: str = "<plan>"
    initial_state: list[Literal] = field(default_factory=list)
    positions: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    recovery_places: dict[str, str] = field(default_factory=dict)   # strategy -> place it works at

    def walk(self) -> Iterator[PlanNode]:
        return self.root.walk()

    def node(self, node_id: str) -> PlanNode:
        """The node with this id; ``KeyError`` naming the known ids otherwise."""
        for n in self.walk():
            if n.id == node_id:
                return n
        raise KeyError(f"plan {self.name!r} has no node {node_id!r}; nodes: "
                       + ", ".join(n.id for n in self.walk()))

    def to_dict(self) -> dict:
        def conv(n: PlanNode) -> dict:
            return {"id": n.id, "operator": n.operator, "operands": dict(n.operands),
                    "resources": list(n.resources),
                    "intended_effects": [list(e) for e in n.intended_effects],
                    "group": n.group, "children": [conv(c) for c in n.children]}
        return {"plan": self.name, "description": self.description, "cell": self.cell,
                "path": self.path, "initial_state": [list(e) for e in self.initial_state],
                "root": conv(self.root)}


def ground(literal: tuple, operands: Mapping[str, str]) -> tuple:
    """Replace ``?var`` arguments of a STRIPS literal by the plan's operands.

    >>> ground(("holding", "?robot", "?part"), {"robot": "robot-1", "part": "p1"})
    ('holding', 'robot-1', 'p1')
    """
    out = []
    for a in literal:
        a = str(a)
        if a.startswith("?") and a[1:] in operands:
            out.append(str(operands[a[1:]]))
        else:
            out.append(a)
    return tuple(out)
