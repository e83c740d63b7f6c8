"""How the supervisor reaches the cell: the :class:`CellPort` protocol (the paper's abstract machine).

:class:`CellPort` is what the dispatcher needs from a cell: read the discrete
sensors and signal-health readings, execute one primitive operator under
continuous monitoring (the low-level monitor watching the operation's
nominal band on every sample), and hand back the behaviour of the action
(GET_BEHAVIOR) as an :class:`Execution`. :data:`MOTIONS` says how each
primitive is executed; :func:`check_positions` that a plan taught the poses
its motions need. :class:`engine.supervisor.frameport.FramePort` implements
the protocol with the frame system.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from kb.errors import Diagnostic
from engine.plans import PlanNode

__all__ = ["Execution", "CellPort", "MOTIONS", "GUARD", "check_positions"]


@dataclass
class Execution:
    """The outcome of one supervised primitive.

    ``kind``: ``done`` (ran to its end), ``deviation`` (the low-level monitor
    stopped it: ``breach`` says channel, sample, value, low, high, amount) or
    ``fault`` (the controller or a sensor failed: ``fault`` is the taxonomy node).
    """

    kind: str = "done"
    breach: dict | None = None
    fault: str | None = None
    message: str = ""
    trace: np.ndarray | None = None
    window: np.ndarray | None = None
    samples: int = 0
    detected_at: int | None = None     # sample index at which the move was stopped
    data: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.kind == "done"


#: The low-level monitor's built-in safety condition (a large force change from the move's start).
GUARD = "collision-guard"


class CellPort(Protocol):
    """What the dispatcher needs of a cell: its sensor readings, and one primitive executed."""

    def sensors(self) -> dict[str, str]: ...

    def execute(self, node: PlanNode, operator: Any, band: Any, *, guard: bool = True) -> Execution: ...

    # Optional, for concurrent stages (engine.supervisor.concurrency): start(node, operator) ->
    # handle | None (a device action started beside the robot), join(node, handle) -> Execution,
    # pause(node, handle) -> dict. A port without them runs a stage's nodes one after the other.


#: How each primitive of kb/operators.yaml is executed with frame methods:
#: (kind, pose operand, pose kind). Poses come from the plan's taught positions.
MOTIONS: dict[str, tuple[str, str, str]] = {
    "move": ("move", "to", "approach"),
    "approach-grasp": ("move", "place", "work"),
    "depart": ("move", "place", "approach"),
    "transfer": ("move", "to", "approach"),
    "approach-ungrasp": ("move", "place", "work"),
    "peg-into-hole": ("move", "base", "insert"),
    "grasp": ("grip", "close", ""),
    "ungrasp": ("grip", "open", ""),
    "feed-part": ("feed", "feeder", ""),
    "exchange-tool": ("tool", "new", ""),
    "calibrate-position": ("calibrate", "place", "touch"),
}

def check_positions(plan: Any) -> list:
    """Diagnostics (``PL117``) for motion nodes whose place has no taught position in the plan."""
    out = []
    for node in plan.walk():
        how = MOTIONS.get(node.operator)
        if node.children or how is None or how[0] != "move":
            continue
        place = node.operands.get(how[1])
        if place is None:
            out.append(Diagnostic(plan.path, node.line, "PL117",
                                  f"node {node.id!r}: {node.operator} needs operand {how[1]!r} (where to move)"))
        elif place not in plan.positions:
            out.append(Diagnostic(plan.path, node.line, "PL117",
                                  f"node {node.id!r}: no taught position for {place!r} under positions:"))
    return out
