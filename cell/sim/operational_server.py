"""The operational server of the simulated cell (paper §V-A).

The paper's robot language had no guarded moves, so a TP emulator decomposed
each motion into increments sent one by one "until some condition is
verified"; an adaptation layer on top added the other robot commands, the
commands of the cell's other resources and the robot's error reports. This
server is that pair for the simulated SCARA. Services
(``request(SERVICE, **params) -> dict``; answers carry ``value``):

- ``GET_POSITION`` → ``[x, y, z, q]`` of the tool mount point, measured.
- ``MOVE_WC(x, y, z, q | target=[x, y, z, q], speed=, until=, guarded=True, post_samples=14)``:
  a straight-line guarded move in increments, one F/T sample per increment.
  Stops with ``status`` ``done`` (target reached), ``condition`` (the LLM
  condition ``until`` held), ``interrupted`` (the LLM found a deviation; the
  robot then holds the last increment while ``post_samples`` more samples are
  recorded around the failure) or ``error`` (unreachable target).
- ``MOVE_JC(m1, m2, m3, m4)``, ``HARDHOME``.
- ``GET_SPEED``/``SET_SPEED``, ``GET_ACCELERATION``/``SET_ACCELERATION``,
  ``GET_OUTPUT``/``SET_OUTPUT`` (``value``), ``GET_ERRORS``.
- ``READ_INPUT(sensor, device=)``: the discrete sensors of §V-A.
- ``GRIPPER(command=open|close, device=)``, ``TOOL_EXCHANGE(tool)``,
  ``FEED(device, wait_s=, mode=)`` (an empty feeder waits ``wait_s`` simulated seconds for its
  supply; ``mode=start`` runs the feed beside the robot's motions, see :meth:`svc_feed`).
"""
from __future__ import annotations

import logging
import math

import numpy as np

from ..link import RequestServer
from .geometry import FINGER_CLOSED, FINGER_OPEN, TOOL_PLACES, TOOLS, fk, ik

__all__ = ["OperationalServer", "NOMINAL_SPEED"]

log = logging.getLogger(__name__)

NOMINAL_SPEED = 0.25       # m/s of the tool mount point at speed 1.0
HOME = (0.30, 0.0, 0.40, 0.0)


def _device(name: str | None) -> str | None:
    return name.replace("_", "-") if isinstance(name, str) else name


#: How long (simulated s) FEED waits for an empty feeder's supply before it gives up.
FEED_WAIT_S = 3.0

#: How long (simulated s) a feeder's escapement takes to present the next part.
FEED_CYCLE_S = 1.0

#: How far (m) a tool exchange backs out of the magazine row after taking the tool.
MAGAZINE_CLEARANCE = 0.15

class OperationalServer(RequestServer):
    """The TP emulator + adaptation layer of one :class:`~cell.sim.scene.SimCell`.

    A move is planned as increments (:meth:`plan`), stepped one sensor sample
    each under the low-level monitor's watch (:meth:`guarded_steps`), settled
    "in position" and, when the monitor stopped it, held while the trace
    around the failure is recorded (:meth:`move`).
    """

    name = "operational_server"

    def __init__(self, sim) -> None:
        super().__init__()
        self.sim = sim
        self.monitor = None
        self.errors: list[dict] = []
        self.last_move: dict | None = None
        self.stop_latency = 3      # increments already sent when a stop is asked
        self.settle_samples = 12   # at most this many samples waiting "in position" after a move
        self.feed_cycle_s = FEED_CYCLE_S

    def _wait(self, seconds: float) -> None:
        # a simulated controller's late or missing answer costs simulated time, not wall time
        self.sim.link_wait_s += float(seconds)

    # -- robot --------------------------------------------------------------------
    def svc_get_position(self) -> dict:
        return {"value": [round(v, 6) for v in self.sim.position()]}

    def svc_move_wc(self, x: float | None = None, y: float | None = None, z: float | None = None,
                    q: float | None = None, *, target=None, speed: float | None = None, until: str | None = None,
                    guarded: bool = True, post_samples: int = 14) -> dict:
        current = self._commanded_pose()
        if target is not None:
            target = list(target) + [current[3]] * (4 - len(target))
        else:
            target = [current[i] if v is None else v for i, v in enumerate((x, y, z, q))]
        return self.move(target, speed=speed, until=until, guarded=guarded, post_samples=post_samples)

    def svc_move_jc(self, m1: float, m2: float, m3: float, m4: float, speed: float | None = None) -> dict:
        return self.move(list(fk(m1, m2, m3, m4)), speed=speed, guarded=True)

    def svc_hardhome(self) -> dict:
        return self.move(list(HOME), guarded=False)

    def svc_get_speed(self) -> dict:
        return {"value": self.sim.speed}

    def svc_set_speed(self, value: float) -> dict:
        if not 0 < float(value) <= 2.0:
            raise ValueError(f"speed {value} outside (0, 2]")
        self.sim.speed = float(value)
        return {"value": self.sim.speed}

    def svc_get_acceleration(self) -> dict:
        return {"value": self.sim.acceleration}

    def svc_set_acceleration(self, value: float) -> dict:
        if not 0 < float(value) <= 2.0:
            raise ValueError(f"acceleration {value} outside (0, 2]")
        self.sim.acceleration = float(value)
        return {"value": self.sim.acceleration}

    def svc_get_output(self) -> dict:
        return {"value": self.sim.output}

    def svc_set_output(self, value: int) -> dict:
        self.sim.output = int(value) & 0xFF
        return {"value": self.sim.output}

    def svc_get_errors(self) -> dict:
        return {"value": list(self.errors)}

    # -- other resources ------------------------------------------------------------
    def svc_read_input(self, sensor: str, device: str | None = None) -> dict:
        return {"value": self.sim.discrete(sensor, _device(device))}

    def svc_gripper(self, command: str, device: str | None = None) -> dict:
        sim = self.sim
        tool = _device(device) or sim.tool_on_wrist
        if tool != sim.tool_on_wrist:
            self._error("gripper", f"{tool} is not on the wrist")
            return {"value": sim.discrete("gripper-state", tool), "ok": False}
        if command == "open":
            sim.release()
            sim._set_fingers(tool, FINGER_OPEN)
            sim.fingers_closed = False
        elif command == "close":
            if sim.faults.active("gripper-not-closing") is not None:
                return {"value": sim.discrete("gripper-state", tool), "ok": False}
            part = sim.part_between_fingers()
            if part is not None:
                sim.grasp(part)
            else:
                sim._set_fingers(tool, FINGER_CLOSED)
            sim.fingers_closed = True
        else:
            raise ValueError(f"gripper command must be open or close, not '{command}'")
        sim.step(20)
        return {"value": sim.discrete("gripper-state", tool), "ok": True}

    def svc_tool_exchange(self, tool: str) -> dict:
        sim = self.sim
        tool = _device(tool)
        if tool not in TOOLS:
            raise ValueError(f"unknown tool '{tool}' (known: {', '.join(TOOLS)})")
        if tool == sim.tool_on_wrist:
            return {"value": tool}
        if sim.grasped is not None:
            self._error("tool-exchange", "cannot exchange the tool while holding a part")
            return {"value": sim.tool_on_wrist, "ok": False}
        if sim.tool_on_wrist is not None:
            place = sim.tool_home[sim.tool_on_wrist]
            x, y = TOOL_PLACES[place]
            self.move([x, y, 0.42, 0.0], guarded=False)
            sim._detach_tool()
            sim._settle_tools()
        if not sim._tool_in_place(sim.tool_home[tool]):
            self._error("tool-exchange", f"{tool} is not in its place")
            return {"value": sim.tool_on_wrist or "none", "ok": False}
        x, y = TOOL_PLACES[sim.tool_home[tool]]
        self.move([x, y, 0.42, 0.0], guarded=False)
        sim._attach_tool(tool)
        # The tool comes out of the magazine with its fingers open, as a tool changer leaves it.
        sim._set_fingers(tool, FINGER_OPEN)
        sim.fingers_closed = False
        sim.step(10)
        # Leave the magazine outward before the next motion: a straight path from a tool
        # place to the feeder would sweep the new tool's fingers through the idle tools.
        self.move([x, y - MAGAZINE_CLEARANCE, 0.42, 0.0], guarded=False)
        return {"value": tool, "ok": True}

    def svc_feed(self, device: str = "feeder-1", wait_s: float | None = None, mode: str | None = None,
                 ticket: int | None = None) -> dict:
        """Present a part: the feeder's escapement runs its cycle (``FEED_CYCLE_S`` simulated s).
        An empty feeder first waits (``wait_s``, default ``FEED_WAIT_S``) for its supply to
        refill it, then gives up: a bounded wait.

        ``mode``: None runs the feed to its end; ``start`` starts it and answers at once with
        its ``ticket`` (the feed then runs in the cell's stepping loop, beside the robot's
        motions); ``wait`` waits for the end of feed ``ticket`` and answers as a whole feed
        does; ``pause`` stops it where it is. A feed asked of a feeder still busy with one
        starts when that one ends. Answers carry the samples and simulated times the feed
        started and finished at (``started_at``/``started_t``, ``finished_at``/``finished_t``).
        """
        sim = self.sim
        dev = _device(device)
        if dev not in sim.feeder_part:
            raise ValueError(f"unknown feeder '{device}'")
        if mode not in (None, "start", "wait", "pause"):
            raise ValueError(f"feed mode must be start, wait or pause, not '{mode}'")
        if mode in ("wait", "pause") and (ticket is None or not (sim.devices.running(int(ticket))
                                                                 or int(ticket) in sim.devices.done)):
            raise ValueError(f"no feed {ticket} of '{device}' was started")
        if mode == "pause":
            paused = sim.devices.pause(dev, int(ticket))
            return {"value": False, "ok": paused is not None, "paused": paused is not None, **(paused or {})}
        if mode != "wait":
            while sim.devices.busy(dev):
                sim.advance_sample()
            wait = FEED_WAIT_S if wait_s is None else float(wait_s)
            started = sim.devices.start(dev, self._feed_action(dev, wait))
            if mode == "start":
                return {"value": "started", "ok": True, **started}
            ticket = started["ticket"]
        asked_at, asked_t = sim.sample_index, round(sim.scene_time, 4)
        while sim.devices.running(int(ticket)):
            sim.advance_sample()
        answer = sim.devices.take(int(ticket))
        answer.update(asked_at=asked_at, asked_t=asked_t)
        return answer

    def _feed_action(self, dev: str, wait: float):
        """The feed as a device action (:mod:`cell.sim.devices`): one ``yield`` per sample."""
        sim = self.sim
        waited = 0.0
        chunk = sim.steps_per_sample * sim.dt
        while not sim.feeder_problem.get(dev) and not sim.supply(dev) and waited < wait:
            yield
            waited += chunk
        if sim.feeder_problem.get(dev) or sim.feeder_stock.get(dev, 0) <= 0:
            why = "a feeder problem" if sim.feeder_problem.get(dev) else f"empty after waiting {waited:.1f} s"
            self._error("feeder", f"{dev} cannot feed ({why})")
            return {"value": False, "ok": False, "waited_s": round(waited, 3)}
        for _ in range(int(round(self.feed_cycle_s / chunk))):
            yield
        sim.feeder_stock[dev] -= 1
        sim.feeder_part[dev] = True
        return {"value": True, "ok": True, "waited_s": round(waited, 3)}

    # -- the guarded move -------------------------------------------------------------
    def _commanded_pose(self) -> list[float]:
        return list(fk(*self.sim.commanded))

    def _error(self, source: str, message: str) -> None:
        self.errors.append({"source": source, "message": message})
        log.info("robot error report: %s: %s", source, message)

    def plan(self, start, target, speed: float | None = None) -> list[list[float]]:
        """The increments of a straight move (minimum-jerk timing), one per sample."""
        sim = self.sim
        v = NOMINAL_SPEED * sim.speed * (speed or 1.0)
        dist = float(np.linalg.norm(np.subtract(target[:3], start[:3])))
        dq = abs(target[3] - start[3])
        sample_dt = sim.dt * sim.steps_per_sample
        n = max(3, int(math.ceil(1.5 * max(dist / v, dq / 2.0) / sample_dt / math.sqrt(sim.acceleration))))
        out = []
        for i in range(1, n + 1):
            s = i / n
            s = s * s * s * (10 - 15 * s + 6 * s * s)
            out.append([a + (b - a) * s for a, b in zip(start, target)])
        return out

    def move(self, target, *, speed: float | None = None, until: str | None = None, guarded: bool = True,
             post_samples: int = 14) -> dict:
        """A straight move to ``target`` (see the module doc for the answer's ``status``)."""
        sim, mon = self.sim, self.monitor
        start = self._commanded_pose()
        try:
            ik(*target)
        except ValueError as exc:
            self._error("move", str(exc))
            return {"status": "error", "message": str(exc), "samples": 0, "deviation": None,
                    "value": self.sim.position()}
        steps = self.plan(start, target, speed)
        mon.begin_action()
        status, dev, index = self.guarded_steps(steps, until=until, guarded=guarded)
        if status == "done":
            status, dev = self._settle(target, guarded)
        if status == "interrupted":
            self._hold_after_stop(steps[index + 1:index + 1 + self.stop_latency], post_samples, dev)
        result = {"status": status, "samples": len(mon.trace), "deviation": dev,
                  "value": [round(v, 6) for v in sim.position()]}
        self.last_move = result
        return result

    def guarded_steps(self, steps, *, until: str | None = None, guarded: bool = True):
        """Send the increments ``steps`` one per sensor sample until one stops the move.

        Each increment sets the joints' targets, advances the world one sample
        (:meth:`SimCell.advance_sample`) and lets the low-level monitor take its
        sample. Returns ``(status, deviation, index)``: ``done`` (every increment
        sent), ``condition`` (the monitor's condition ``until`` held) or
        ``interrupted`` (the monitor found a deviation), with the index of the
        last increment sent (-1 when there were none).
        """
        sim, mon = self.sim, self.monitor
        status, dev = "done", None
        index = -1
        for index, pose in enumerate(steps):
            sim._hold_joints(ik(*pose))
            sim.advance_sample()
            dev = mon.sample(evaluate=guarded)
            if until is not None and mon.condition_holds(until):
                status = "condition"
                break
            if dev is not None:
                status = "interrupted"
                break
        return status, dev, index

    def _settle(self, target, guarded: bool):
        """ "In position": wait (a few samples at most) until the robot settles on the target."""
        sim, mon = self.sim, self.monitor
        dev = None
        for _ in range(self.settle_samples):
            err = np.subtract(sim.position(), target)
            if np.abs(err[:3]).max() < 0.001 and abs(err[3]) < 0.02:
                break
            sim.advance_sample()
            dev = mon.sample(evaluate=guarded)
            if dev is not None:
                return "interrupted", dev
        return "done", dev

    def _hold_after_stop(self, sent, post_samples: int, dev: dict) -> None:
        """After the monitor stopped a move: the increments already ``sent`` run, then the robot holds.

        The TP emulator sends increments ahead: those already sent run before the
        stop takes effect; then the robot holds the last one and the monitor keeps
        recording, since the trace around the failure is what diagnosis needs.
        """
        sim, mon = self.sim, self.monitor
        for k in range(post_samples):
            if k < len(sent):
                sim._hold_joints(ik(*sent[k]))
            sim.advance_sample()
            mon.sample(evaluate=False)
        sim.stops.append((sim.sample_index, len(sim.contact_log)))
        self._error("move", f"move interrupted by the low-level monitor ({dev['name']})")
