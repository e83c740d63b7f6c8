"""The cell port over the frame system: sensors read from frame slots, primitives run by frame methods.

:class:`FramePort` implements :class:`~engine.supervisor.cellport.CellPort` with
frame slots and methods of the cell model (``kb/cell/*.yaml``): reading a slot
fires its if-read demon, which asks the cell's servers; nothing here knows
PyBullet. Swapping the simulator for a real controller means binding other
servers to the same frames. :data:`SENSOR_SLOTS` says which slot each discrete
sensor is read from.
"""
from __future__ import annotations

import logging
from typing import Any, Mapping

import numpy as np

from cell.errors import ControllerFault
from engine.plans import PlanNode
from engine.supervisor.cellport import GUARD, MOTIONS, Execution
from engine.supervisor.linkreads import SENSOR_SLOTS, ask_snapshot, from_snapshot, read_together

__all__ = ["FramePort", "SENSOR_SLOTS", "slot_text"]

log = logging.getLogger(__name__)

def slot_text(value: Any) -> str:
    """A frame slot's value as a sensor reading (``true``/``false``, ``none``, the text)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Mapping) and "value" in value:
        return slot_text(value["value"])
    if value is None:
        return "none"
    return str(value)


def _frame(name: str) -> str:
    """Plan names are kebab-case (``feeder-1``); cell-model frames snake_case (``feeder_1``)."""
    return str(name).replace("-", "_")


#: A place whose taught poses include ``touch`` is a positioning device (Fig. 3): the pose
#: where the closed finger tips touch the top of a part seated in it.
TOUCH_POSE = "touch"
#: Placing a part into a positioning device: the move down stops on the device's own contact
#: condition (the expected contact, a success), not on the collision guard.
DEVICE_CONTACT = ("device-contact", "force", ">", 20.0)
#: Calibration by touch: the closed fingers go down on the part's top, slowly, until this force.
TOUCH = ("calibration-touch", "force", ">", 25.0)
TOUCH_SPEED = 0.2          # of the nominal speed: about 0.8 mm per monitor sample
TOUCH_STROKE = 0.015       # m searched below the taught touch height
TOUCH_TOLERANCE = 0.004    # m: a part whose top is further from the taught height is not seated
PROBE_BACK = 0.025         # m backed off along the reverse motion after a stop (the active probe)
PROBE_SPEED = 0.2          # of the nominal speed
PROBE_HOLDS = 2            # short holds at the backed-off pose, recorded after the back-off


class FramePort:
    """A :class:`~engine.supervisor.cellport.CellPort` over a ``cell.frames.FrameSystem`` (slots, methods, servers).

    ``positions`` are the plan's taught poses (``Plan.positions``); ``robot``
    the robot component frame whose (inherited) methods move it; the
    low-level monitor is reached through the server the frames are bound to.

    Continuous monitoring: before a monitored motion the operation's nominal
    band is given to the low-level monitor (DEFINE_PROFILE, MONITOR_PROFILE);
    the operational server runs the move in increments and the monitor checks
    every sample, stopping the move on a deviation; GET_BEHAVIOR returns the
    trace, from which the 15-sample window around the failure is cut for
    diagnosis (the paper's window length).

    Positioning devices (Fig. 3): a place whose taught poses include ``touch``.
    The approach into one stops on the device's own contact condition (the
    contact is expected there), and ``calibrate-position`` measures the part
    lying in it by touch; the next grasp there goes to the measured pose.
    """

    WINDOW = 15

    def __init__(self, frames: Any, *, positions: Mapping[str, Mapping[str, list[float]]] | None = None,
                 robot: str = "scara_1", controller: str = "scara_ctrl_1", tool_frame: str = "gripper_1",
                 magazine: str = "tool_magazine_1", monitor: str = "low_level_monitor") -> None:
        self.frames = frames
        self.positions = dict(positions or {})
        self.robot = robot
        self.controller = controller
        self.tool_frame = tool_frame
        self.magazine = magazine
        self.monitor = monitor
        self.probe_back = PROBE_BACK
        self.new_run()

    def new_run(self) -> None:
        """Forget what the previous plan run left (motion start poses, calibrations,
        traces): a run starts from what the cell reports now."""
        self.last_move: dict | None = None
        self._starts: dict[str, list[float]] = {}   # node id -> pose where its motion first started
        self.calibrated: dict[str, list[float]] = {}  # place -> grasp pose measured by calibrate-position
        self.last_calibration: dict | None = None
        self.last_trace: dict[str, np.ndarray] = {}  # node id -> trace of its last motion (GET_BEHAVIOR)
        self._snapshot: dict | None = None   # the sensors a deviation came with (the OPC UA link)

    # -- sensors
    def _llm(self, service: str, **params: Any) -> dict:
        return self.frames.server(self.monitor).request(service, **params)

    def sensors(self) -> dict[str, str]:
        """Every discrete sensor (read through its frame slot) and the two signal-health readings."""
        out: dict[str, str] = {}
        controller = "ok"
        dead: set[str] = set()   # servers that did not answer: not asked again in this round
        wanted = {name: (self.tool_frame if frame == "$tool" else frame, slot)
                  for name, (frame, slot) in SENSOR_SLOTS.items()}
        # the controller's health goes with the sensors when the monitor is behind the same link
        snap, self._snapshot = self._snapshot, None   # used once
        read = from_snapshot(snap, wanted) or read_together(
            self.frames, wanted, {"controller": (self.monitor, "CONSULT_SENSOR", {"sensor": "controller"})})
        # Which tool is on the wrist first: the gripper state is read from that tool's frame
        # (read after it, the first reading after a tool change was the old gripper's).
        for name in sorted(SENSOR_SLOTS, key=lambda n: n != "tool-attached"):
            frame, slot = SENSOR_SLOTS[name]
            frame = self.tool_frame if frame == "$tool" else frame
            try:
                server = self.frames.resolve(frame, slot).slot.if_read.server
            except Exception:  # no demon: a plain slot, read as is
                server = None
            if server in dead:
                continue
            try:
                if name in read and wanted[name] == (frame, slot):
                    value = read[name]
                    if isinstance(value, ControllerFault):
                        raise value
                else:   # not read together (a plain slot, an in-process server, another tool)
                    value = self.frames.get(frame, slot)
                out[name] = slot_text(value)
                if name == "tool-attached" and out[name] != "none":
                    self.tool_frame = _frame(out[name])
            except ControllerFault as exc:
                # The device did not answer: no reading; the controller's health says why.
                controller = {"controller-not-answering": "timeout", "connection-lost": "disconnected",
                              "controller-late": "late"}.get(exc.fault, "timeout")
                dead.add(server)
                log.info("sensor %s unreadable: %s", name, exc)
        try:
            if self.monitor not in dead:
                c = read["controller"] if "controller" in read else self._llm("CONSULT_SENSOR", sensor="controller")
                if isinstance(c, ControllerFault):
                    raise c
                c = slot_text(c)
                controller = c if controller == "ok" else controller
        except ControllerFault as exc:
            log.info("controller health unreadable: %s", exc)
        out = {n: out[n] for n in SENSOR_SLOTS if n in out}
        out["controller"] = controller
        return out

    # -- execution
    def pose_of(self, place: str | None, kind: str = "approach") -> list[float]:
        """The taught mount pose ``[x, y, z, q]`` of ``place`` (``kind``: approach or work)."""
        return self._pose(place, kind)

    def _pose(self, place: str | None, kind: str) -> list[float]:
        if place is None:
            raise KeyError("the node names no place to move to")
        poses = self.positions.get(place)
        if not poses:
            raise KeyError(f"no taught position for {place!r} (plan positions: {', '.join(self.positions)})")
        if kind == "work" and place in self.calibrated:
            # the grasp pose measured by the last calibration of the part in this device
            return list(self.calibrated[place])
        pose = poses.get(kind) or poses.get("approach")
        return list(pose)

    def is_positioning_device(self, place: str | None) -> bool:
        """Whether ``place`` is a positioning device (its taught poses include ``touch``)."""
        return bool(place) and TOUCH_POSE in (self.positions.get(place) or {})

    def execute(self, node: PlanNode, operator: Any, band: Any, *, guard: bool = True,
                retry: bool = False) -> Execution:
        """Run one primitive. ``retry``: the node ran before and was stopped; a motion first
        backs off to where it started (unmonitored), so the band, indexed by the sample
        number from the start of the motion, fits the motion again."""
        how = MOTIONS.get(node.operator)
        if how is None:
            return Execution(kind="fault", fault="controller-fault",
                             message=f"the cell has no motion for operator {node.operator!r}")
        kind, arg, pose_kind = how
        try:
            if kind == "move" and node.operator == "approach-grasp" \
                    and slot_text(self.frames.get(self.tool_frame, "gripper_state")) != "open":
                # The approach to a grasp is made with open fingers (after a lost part they are closed).
                self.frames.call(self.tool_frame, "grip", "open")
            if kind == "move":
                if node.id in self._starts:
                    # the node moved before in this run (a retry, or a re-dispatch after a
                    # recovery elsewhere): start again from where its motion first started
                    back = self._move(node, self._starts[node.id], None, False, record_start=False)
                    if back.kind == "fault":
                        return back
                place = node.operands.get(arg)
                if node.operator == "approach-ungrasp" and self.is_positioning_device(place):
                    # Into a positioning device the part goes down until it touches the device
                    # (the slopes of its nest, or its floor): that contact is expected, so the
                    # move stops on the device's own condition, not on the collision guard,
                    # and a part tilted in the fingers is put down where it first touches.
                    self.calibrated.pop(place, None)
                    return self._move(node, self._pose(place, pose_kind), None, False, until=DEVICE_CONTACT)
                return self._move(node, self._pose(place, pose_kind), band, guard)
            if kind == "calibrate":
                return self._calibrate(node, node.operands.get(arg))
            if kind == "grip":
                ans = self.frames.call(self.tool_frame, "grip", arg)
                return Execution(kind="done", data={"answer": ans})
            if kind == "feed":
                ans = self.frames.call(_frame(node.operands.get(arg, "feeder-1")), "feed")
                return Execution(kind="done", data={"answer": ans})
            if kind == "tool":
                ans = self.frames.call(self.magazine, "exchange_tool", node.operands.get(arg))
                on_wrist = slot_text(ans)   # the answer's value: the tool on the wrist afterwards
                if on_wrist not in ("none", ""):
                    # the next grip goes to the tool now on the wrist, whether or not the
                    # sensors are read in between
                    self.tool_frame = _frame(on_wrist)
                return Execution(kind="done", data={"answer": ans})
        except ControllerFault as exc:
            return Execution(kind="fault", fault=exc.fault, message=str(exc))
        return Execution(kind="fault", fault="controller-fault", message=f"unknown motion kind {kind}")

    # -- device actions beside the robot (a concurrent stage)
    def start(self, node: PlanNode, operator: Any) -> dict | None:
        """Start primitive ``node`` on its device without waiting for its end, when its device
        runs beside the robot (a feed); None when the node must run as a whole (a motion).
        The answer says the sample it started at."""
        from cell.errors import ControllerFault

        how = MOTIONS.get(node.operator)
        if how is None or how[0] != "feed":
            return None
        frame = _frame(node.operands.get(how[1], "feeder-1"))
        try:
            ans = self.frames.call(frame, "feed", mode="start")
        except ControllerFault:
            return None     # the device did not take it: the node runs as a whole, and faults there
        return {"frame": frame, "answer": ans} if isinstance(ans, Mapping) and ans.get("ok") else None

    def join(self, node: PlanNode, started: dict) -> Execution:
        """Wait for the end of a node :meth:`start` started; its :class:`Execution`."""
        from cell.errors import ControllerFault

        try:
            ans = self.frames.call(started["frame"], "feed", mode="wait", ticket=started["answer"]["ticket"])
        except ControllerFault as exc:
            return Execution(kind="fault", fault=exc.fault, message=str(exc))
        return Execution(kind="done", data={"answer": ans})

    def pause(self, node: PlanNode, started: dict) -> dict:
        """Stop a node :meth:`start` started where it is (its effects not applied)."""
        return dict(self.frames.call(started["frame"], "feed", mode="pause", ticket=started["answer"]["ticket"]))

    def _move(self, node: PlanNode, pose: list[float], band: Any, guard: bool = True, *,
              record_start: bool = True, until: tuple | None = None, speed: float | None = None) -> Execution:
        """One guarded move to ``pose``. ``until``: a low-level monitor condition
        ``(name, channel, op, threshold)`` that ends the move as a success when it holds
        (``data["stopped_on"]`` then names it)."""
        profile = None
        try:
            if record_start and node.id not in self._starts:
                self._starts[node.id] = list(self.frames.get(self.robot, "current_position"))
            if not guard:
                self._llm("STOP_EVALUATION", name=GUARD)
            self.frames.set(self.controller, "speed", float(speed or node.speed or 1.0))
            if band is not None:
                profile = f"band-{node.operator}"
                self._llm("DEFINE_PROFILE", name=profile, low=band.low.tolist(), high=band.high.tolist())
                self._llm("MONITOR_PROFILE", name=profile)
            self._snapshot = None   # a move makes the last one old
            link = ask_snapshot(self.frames, self.monitor, self.tool_frame)
            if until is not None:
                name, channel, op, threshold = until
                self._llm("DEFINE_CONDITION", name=name, channel=channel, op=op, threshold=threshold)
                ans = self.frames.call(self.robot, "move_guarded", *pose, name)
            else:
                ans = self.frames.call(self.robot, "move_wc", *pose)
            resets = ([("MONITOR_PROFILE", {"name": None})] if profile is not None else []) \
                + ([("START_EVALUATION", {"name": GUARD})] if not guard else [])
            snap = ans.pop("snapshot", None) if isinstance(ans, dict) else None
            if snap is not None and link is not None:
                # the deviation came with the trace and the sensors, taken beside the controller
                # when it stopped the move: nothing to ask before the diagnosis; the monitor's
                # resets go out in front of the next request
                behavior, sent = snap["requests"][0], True
                self._snapshot = snap
                link.defer(self.monitor, resets)
            else:
                behavior, sent = self._behavior(resets)
            if sent:   # the resets went with the trace's request
                profile, guard = None, True
            if isinstance(behavior, Exception):
                raise behavior
        except ControllerFault as exc:
            return Execution(kind="fault", fault=exc.fault, message=str(exc))
        finally:
            try:
                if profile is not None:
                    self._llm("MONITOR_PROFILE", name=None)
                if not guard:
                    self._llm("START_EVALUATION", name=GUARD)
            except ControllerFault:
                pass
        self.last_move = ans
        trace = np.asarray(behavior.get("trace") or [], dtype=float).reshape(-1, 6)
        if record_start:  # not for the back-off before a retry
            self.last_trace[node.id] = trace
        dev = ans.get("deviation") if isinstance(ans, Mapping) else None
        status = ans.get("status") if isinstance(ans, Mapping) else "done"
        if dev is None and status == "error":
            return Execution(kind="fault", fault="robot-error-reported", message=str(ans.get("message")),
                             trace=trace, samples=len(trace))
        if dev is None:
            data = {"stopped_on": until[0]} if until is not None and status == "condition" else {}
            if isinstance(ans, Mapping) and ans.get("value") is not None:
                data["position"] = list(ans["value"])
            return Execution(kind="done", trace=trace, samples=len(trace), data=data)
        i = int(dev.get("sample") or 0)
        window = self._window(trace, i)
        if dev.get("kind") == "signal":
            return Execution(kind="fault", fault=str(dev.get("name")), message="force/torque signal "
                             + str(dev.get("name")), trace=trace, window=window, samples=len(trace),
                             detected_at=i, breach=dict(dev))
        return Execution(kind="deviation", breach=dict(dev), trace=trace, window=window,
                         samples=len(trace), detected_at=i)

    def _behavior(self, resets: list[tuple[str, dict]]) -> tuple[Any, bool]:
        """The low-level monitor's trace of the last move (GET_BEHAVIOR; or the exception it
        gave when the resets went with it), and whether the
        monitor's ``resets`` after it went too: through a link that sends many requests in one
        exchange (``link.request_many``, the OPC UA link) they go right behind it, in order, and
        the supervisor waits one round trip; elsewhere the caller sends them one at a time."""
        from cell.errors import ControllerFault

        many = getattr(getattr(self.frames.server(self.monitor), "link", None), "request_many", None)
        if not resets or not callable(many):
            return self._llm("GET_BEHAVIOR"), False
        answers = many(self.monitor, [("GET_BEHAVIOR", {})] + resets)
        for answer in answers[1:]:   # a reset that faulted: as one sent alone, not the move's fault
            if isinstance(answer, ControllerFault):
                log.info("monitor reset after the move failed: %s", answer)
            elif isinstance(answer, Exception):
                raise answer
        return answers[0], True

    def probe(self, node: PlanNode) -> dict | None:
        """The active probe after ``node``'s motion was stopped: back off ``probe_back`` m along the reverse of the
        interrupted motion (slowly, the collision guard off: the contact force is released on
        purpose) and hold there, recording the wrist's force/torque sensor.

        A still object stays where it was met: once the fingers leave it the force drops to
        the rest reading and stays there. A moving object keeps coming: it follows the robot
        back and presses on, or its push keeps changing. Returns the recorded samples
        (``trace``: the back-off then the holds) and how far the robot backed off; None when
        the motion's direction is not known, the probe is off (``probe_back`` 0) or the
        controller refused.
        """
        if self.probe_back <= 0 or node.id not in self._starts or MOTIONS.get(node.operator, ("",))[0] != "move":
            return None
        try:
            here = np.asarray(self.frames.get(self.robot, "current_position"), dtype=float)
            start = np.asarray(self._starts.get(node.id), dtype=float)
            how = MOTIONS.get(node.operator)
            target = np.asarray(self._pose(node.operands.get(how[1]), how[2]), dtype=float)
        except (ControllerFault, TypeError, ValueError, KeyError):
            return None
        d = target[:3] - start[:3]
        n = float(np.linalg.norm(d))
        if n < 1e-6:
            return None
        back = list(here[:3] - self.probe_back * d / n) + [float(here[3])]
        parts = []
        for k in range(1 + PROBE_HOLDS):
            ex = self._move(node, back, None, False, record_start=False, speed=PROBE_SPEED)
            if ex.kind == "fault":
                return None
            if ex.trace is not None and len(ex.trace):
                parts.append(ex.trace)
        if not parts:
            return None
        trace = np.vstack(parts)
        return {"trace": trace, "back_m": self.probe_back, "backoff_samples": int(len(parts[0]))}

    def _calibrate(self, node: PlanNode, place: str | None) -> Execution:
        """Calibrate the position of the part lying in the positioning device ``place`` by touch.

        The gripper closes (on nothing) above the device and goes down slowly on the part's
        top until the wrist's force/torque sensor feels the contact; the height where it
        stopped, against the taught ``touch`` pose, says whether the part lies seated in the
        nest and by how much its grasp pose differs in height from the taught one. Across,
        the nest's pocket holds the part to its clearance (2.5 mm), well inside the open
        fingers' reach. ``data["effects"]`` is False when the part was not found (no
        contact in the search stroke) or is not seated (contact too high): its position is
        then not calibrated and the step's intended effect is not met.
        """
        if not self.is_positioning_device(place):
            return Execution(kind="fault", fault="controller-fault",
                             message=f"{place!r} has no taught touch pose: it is not a positioning device")
        poses = self.positions[place]
        touch = list(poses[TOUCH_POSE])
        above = list(poses.get("approach") or touch)
        work = list(poses.get("work") or above)
        self.calibrated.pop(place, None)
        self.frames.call(self.tool_frame, "grip", "close")
        if np.abs(np.subtract(self.frames.get(self.robot, "current_position"), above)).max() > 1e-3:
            first = self._move(node, above, None, True, record_start=False)
            if not first.ok:
                return first
        low = touch[:2] + [touch[2] - TOUCH_STROKE, touch[3]]
        down = self._move(node, low, None, False, until=TOUCH, speed=TOUCH_SPEED)
        if down.kind == "fault":
            return down
        found = down.data.get("stopped_on") == TOUCH[0]
        measured = (down.data.get("position") or low)[2]
        # back up off the part (the guard would take the released contact force for a
        # collision) and open the fingers for the grasp
        back = self._move(node, above, None, False, record_start=False)
        self.frames.call(self.tool_frame, "grip", "open")
        if back.kind == "fault":
            return back
        dz = float(measured - touch[2])
        seated = found and abs(dz) <= TOUCH_TOLERANCE
        result = {"place": place, "touched": found, "touch_z": round(float(measured), 4),
                  "taught_z": touch[2], "dz": round(dz, 4), "seated": seated}
        if seated:
            grasp = [work[0], work[1], work[2] + dz, work[3]]
            self.calibrated[place] = grasp
            result["grasp_pose"] = [round(v, 4) for v in grasp]
            result["message"] = f"part seated in {place}: grasp height corrected by {dz * 1000:+.1f} mm"
        elif not found:
            result["message"] = (f"no part in {place}: nothing touched within {TOUCH_STROKE * 1000:.0f} mm "
                                 f"below the taught height")
        else:
            result["message"] = f"part not seated in {place}: its top is {dz * 1000:+.1f} mm from the taught height"
        self.last_calibration = result
        log.info("calibration: %s", result["message"])
        return Execution(kind="done", trace=down.trace, samples=down.samples,
                         data={"calibration": result, "effects": seated})

    def _window(self, trace: np.ndarray, sample: int) -> np.ndarray | None:
        if len(trace) == 0:
            return None
        w = self.WINDOW
        if len(trace) < w:
            trace = np.vstack([trace, np.repeat(trace[-1:], w - len(trace), axis=0)])
        start = int(min(max(0, sample - 1), len(trace) - w))
        return trace[start:start + w].copy()
