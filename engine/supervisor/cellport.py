"""How the supervisor reaches the cell: through the frame system only (the paper's abstract machine).

:class:`CellPort` is what the dispatcher needs from a cell: read the discrete
sensors and signal-health readings, execute one primitive operator under
continuous monitoring (the low-level monitor watching the operation's
nominal band on every sample), and hand back the behaviour of the action
(GET_BEHAVIOR). :class:`FramePort` implements it with frame slots and
methods of the cell model (``kb/cell/*.yaml``): reading a slot fires its
if-read demon, which asks the cell's servers; nothing here knows PyBullet.
Swapping the simulator for a real controller means binding other servers to
the same frames.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any, Mapping, Protocol

import numpy as np

from engine.plans import PlanNode

__all__ = ["Execution", "CellPort", "FramePort", "SENSOR_SLOTS"]

log = logging.getLogger(__name__)

#: Discrete sensors (kb/sensors.yaml) and the frame slot each is read from.
SENSOR_SLOTS: dict[str, tuple[str, str]] = {
    "gripper-state": ("$tool", "gripper_state"),
    "part-in-feeder": ("feeder_1", "part_present"),
    "feeder-stock": ("feeder_1", "stock"),
    "feeder-problem": ("feeder_1", "problem"),
    "tool-attached": ("tool_magazine_1", "tool_on_wrist"),
    "tool-in-place-1": ("tool_place_1", "tool_present"),
    "tool-in-place-2": ("tool_place_2", "tool_present"),
    "tool-in-place-3": ("tool_place_3", "tool_present"),
    "jig-present": ("fixture_1", "jig_present"),
    "ft-signal": ("ft_sensor_1", "signal"),
}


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


class CellPort(Protocol):
    def sensors(self) -> dict[str, str]: ...

    def execute(self, node: PlanNode, operator: Any, band: Any) -> Execution: ...


def _text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Mapping) and "value" in value:
        return _text(value["value"])
    return str(value)


class FramePort:
    """A :class:`CellPort` over a ``cell.frames.FrameSystem``.

    ``runner`` executes one primitive through the frames and returns an
    :class:`Execution`; the default asks the robot controller's frame for the
    operation (method ``run_operation`` when the cell model has it).
    """

    def __init__(self, frames: Any, *, tool_frame: str = "gripper_1", runner: Any = None) -> None:
        self.frames = frames
        self.tool_frame = tool_frame
        self._runner = runner

    def sensors(self) -> dict[str, str]:
        out: dict[str, str] = {}
        for name, (frame, slot) in SENSOR_SLOTS.items():
            frame = self.tool_frame if frame == "$tool" else frame
            out[name] = _text(self.frames.get(frame, slot))
        return out

    def execute(self, node: PlanNode, operator: Any, band: Any) -> Execution:
        if self._runner is None:
            raise NotImplementedError("FramePort needs a runner for primitives")
        return self._runner(node, operator, band)
