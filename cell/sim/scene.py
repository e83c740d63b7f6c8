"""The simulated B-LEARN assembly cell (paper §V-A) in PyBullet: building the scene, the SimCell.

One SCARA robot with a six-axis force/torque sensor between flange and tool
adapter, three grippers in a tool magazine of three places, two feeders, a
fixture with a jig, the part, and a pool of foreign objects used to provoke
external exceptions. DIRECT mode by default (headless, deterministic); ``gui=True``
opens a window for a person to watch. Dimensions and kinematics are in
:mod:`cell.sim.geometry`.

:class:`SimCell` is the scene with its two controller servers (the
:class:`~cell.sim.operational_server.OperationalServer` and the
:class:`~cell.sim.low_level_monitor.LowLevelMonitor`). Its parts live by
concept: the grippers in :mod:`cell.sim.gripper`, the sensors in
:mod:`cell.sim.sensors`, provocations and device faults in
:mod:`cell.sim.faults`. This module holds the bodies, the robot's joints and
the world's clock: :meth:`SimCell.advance_sample` runs the world for one
sensor sample, the tick every controller's motion is stepped on.

Between episodes the scene is reset with ``restoreState`` (no URDF reloads),
which keeps training fast.
"""
from __future__ import annotations

import logging
import math
import time
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .bullet import QuietStderr, p
from .devices import DeviceActions
from .faults import FaultState, Faults, Obstacle
from .geometry import (DEFECTIVE_HALF, DT, FEEDER_TOP, FEEDERS, FINGER_OPEN, FIXTURE_TOP, FIXTURE_XY, JIG_POCKET,
                       JOINT_FORCES, NEST_POCKET, NEST_RISE, OBJECT_SIZES, PARK, PART_HALF, PART_MASS,
                       POSITIONING_DEVICE, STEPS_PER_SAMPLE, TOOL_PLACE_TOP, TOOL_PLACES, TOOL_SCALE, TOOLS, fk, ik)
from .gripper import Gripper
from .low_level_monitor import LowLevelMonitor
from .operational_server import OperationalServer
from .render import write_png
from .sensors import ContactEvent, Sensors

__all__ = ["SimCell"]

log = logging.getLogger(__name__)


def _urdf(name: str) -> str:
    return str(Path(str(resources.files("cell.sim") / "urdf" / name)))


class SimCell(Gripper, Sensors, Faults):
    """The PyBullet scene of the B-LEARN cell, with its two servers.

    ``server`` is the :class:`~cell.sim.operational_server.OperationalServer`, ``monitor``
    the :class:`~cell.sim.low_level_monitor.LowLevelMonitor`; bind them to a frame system
    with :meth:`bind`.

    >>> sim = SimCell(seed=1)
    >>> sim.server.request("READ_INPUT", sensor="tool-attached")["value"]
    'gripper-1'
    >>> sim.close()
    """

    def __init__(self, seed: int = 0, gui: bool = False, *, dt: float = DT,
                 steps_per_sample: int = STEPS_PER_SAMPLE) -> None:
        self.seed = seed
        self.gui = gui
        self.dt = dt
        self.steps_per_sample = steps_per_sample
        self.rng = np.random.default_rng(seed)
        with QuietStderr():
            self.client = p.connect(p.GUI if gui else p.DIRECT)
        self._closed = False
        self.steps_run = 0
        self.link_wait_s = 0.0          # simulated seconds clients waited on the servers' link faults
        self._mass_cache: dict[int, list[float]] = {}
        self._prev_momentum = None
        self._ft_now = np.zeros(6)
        self.faults = FaultState()
        # the actions of devices other than the robot, advanced in the same stepping loop
        self.devices = DeviceActions(lambda: self.sample_index, lambda: self.scene_time)
        self._build()
        self.server = OperationalServer(self)
        self.monitor = LowLevelMonitor(self)
        self.server.monitor = self.monitor
        # The simulated controllers answer in simulated time: how long a request took on this
        # machine (a move simulated slowly on a loaded machine, or paced to real time in the
        # GUI) is not the controller's latency. Only the simulated link faults time out
        # (controller-not-answering, controller-late past the timeout, connection-lost).
        self.server.enforce_elapsed = self.monitor.enforce_elapsed = False
        self.provocation = None
        self.last_truth: dict[str, Any] = {}
        self._state = p.saveState(physicsClientId=self.client)
        self.reset()

    # -- building -----------------------------------------------------------------
    def _p(self, fn, *args, **kwargs):
        return fn(*args, physicsClientId=self.client, **kwargs)

    def _box(self, half, pos, mass=0.0, rgba=(0.7, 0.7, 0.7, 1)) -> int:
        col = self._p(p.createCollisionShape, p.GEOM_BOX, halfExtents=half)
        vis = self._p(p.createVisualShape, p.GEOM_BOX, halfExtents=half, rgbaColor=rgba)
        return self._p(p.createMultiBody, mass, col, vis, basePosition=pos)

    def _build(self) -> None:
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(self.dt, physicsClientId=c)
        p.setPhysicsEngineParameter(numSolverIterations=10, deterministicOverlappingPairs=1, physicsClientId=c)
        if self.gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=c)
        plane = self._p(p.createCollisionShape, p.GEOM_PLANE)
        self.plane = self._p(p.createMultiBody, 0, plane)
        self.robot = self._p(p.loadURDF, _urdf("scara.urdf"), useFixedBase=True,
                             flags=p.URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS)
        self.ft_joint = 4
        self.names: dict[int, str] = {self.plane: "floor", self.robot: "arm"}
        # static devices
        self.feeder_bodies = {}
        for name, (x, y) in FEEDERS.items():
            b = self._box((0.06, 0.06, FEEDER_TOP / 2), (x, y, FEEDER_TOP / 2), rgba=(0.3, 0.6, 0.3, 1))
            self.feeder_bodies[name] = b
            self.names[b] = name
        fx, fy = FIXTURE_XY
        self.fixture = self._box((0.07, 0.07, FIXTURE_TOP / 2), (fx, fy, FIXTURE_TOP / 2), rgba=(0.4, 0.4, 0.45, 1))
        self.names[self.fixture] = "fixture"
        self.jig = self._jig((fx, fy, FIXTURE_TOP))
        self.names[self.jig] = "jig"
        px, py = FEEDERS[POSITIONING_DEVICE]
        self.nest = self._nest((px, py, FEEDER_TOP))
        self.names[self.nest] = "positioning-device"
        self.place_bodies = {}
        for name, (x, y) in TOOL_PLACES.items():
            b = self._box((0.05, 0.05, 0.005), (x, y, TOOL_PLACE_TOP - 0.005), rgba=(0.35, 0.3, 0.25, 1))
            self.place_bodies[name] = b
            self.names[b] = name
        # tools
        self.tools: dict[str, int] = {}
        for tool, (place) in zip(TOOLS, TOOL_PLACES):
            x, y = TOOL_PLACES[place]
            b = self._p(p.loadURDF, _urdf("gripper.urdf"), basePosition=(x, y, TOOL_PLACE_TOP + 0.06 * TOOL_SCALE[tool] + 0.3),
                        globalScaling=TOOL_SCALE[tool])
            # the tool hangs on the wrist by a constraint; without some damping its
            # inertia swings the light wrist around its target after a rotation
            self._p(p.changeDynamics, b, -1, angularDamping=5.0)
            self.tools[tool] = b
            self.names[b] = tool
        self.tool_home = {t: pl for t, pl in zip(TOOLS, TOOL_PLACES)}
        # parts: the good one and a defective (oversized) one
        self.part = self._box(PART_HALF, PARK, mass=PART_MASS, rgba=(0.85, 0.2, 0.2, 1))
        self.defective_part = self._box(DEFECTIVE_HALF, (PARK[0], PARK[1] + 0.5, PARK[2]), mass=PART_MASS,
                                        rgba=(0.6, 0.1, 0.1, 1))
        self.names[self.part] = "part"
        self.names[self.defective_part] = "part"
        for b in (self.part, self.defective_part):
            self._p(p.changeDynamics, b, -1, lateralFriction=0.6)
        # foreign objects, each held by a "hand" constraint (still or moving)
        self.obstacles: list[Obstacle] = []
        k = 0
        for size, halves in OBJECT_SIZES.items():
            for half in halves:
                pos = (PARK[0] + 0.3 * k, PARK[1] - 1.0, PARK[2])
                b = self._box((half, half, half), pos, mass=0.5, rgba=(0.9, 0.8, 0.2, 1))
                cid = self._p(p.createConstraint, b, -1, -1, -1, p.JOINT_FIXED, (0, 0, 0), (0, 0, 0), pos)
                self._p(p.changeConstraint, cid, jointChildPivot=pos, maxForce=1000)
                name = f"object-{k + 1}"
                self.obstacles.append(Obstacle(b, half, size, cid, name))
                self.names[b] = name
                k += 1
        # attach gripper-1 and settle every tool on its place
        self.tool_on_wrist: str | None = None
        self._tool_cid: int | None = None
        self._grasp_cid: int | None = None
        self.grasped: int | None = None
        self._latches: dict[str, int] = {}
        self._settle_tools()
        self._attach_tool("gripper-1")
        self.teleport(0.30, 0.0, 0.40, 0.0)
        for _ in range(30):
            self._p(p.stepSimulation)

    def _jig(self, base) -> int:
        x, y, z = base
        # a plate with a pocket of four walls, as one compound static body
        halves = [(0.06, 0.06, 0.005)]
        offs = [(0, 0, 0.005)]
        wall_t, wall_h = 0.012, 0.0075
        inner = JIG_POCKET + wall_t
        for sx, sy, hx, hy in ((1, 0, wall_t, inner + wall_t), (-1, 0, wall_t, inner + wall_t),
                               (0, 1, inner - wall_t, wall_t), (0, -1, inner - wall_t, wall_t)):
            halves.append((hx, hy, wall_h))
            offs.append((sx * inner, sy * inner, 0.01 + wall_h))
        col = self._p(p.createCollisionShapeArray, [p.GEOM_BOX] * 5, halfExtents=halves, collisionFramePositions=offs)
        vis = self._p(p.createVisualShapeArray, [p.GEOM_BOX] * 5, halfExtents=halves, visualFramePositions=offs,
                      rgbaColors=[(0.6, 0.5, 0.3, 1)] * 5)
        return self._p(p.createMultiBody, 0, col, vis, basePosition=(x, y, z))

    def _nest(self, base) -> int:
        """The positioning device: four plates sloping at 45 degrees around a pocket, one static body."""
        slope = NEST_RISE * math.sqrt(2.0)          # length of a plate along its slope
        t = 0.002                                   # half thickness of a plate
        # centre of a plate: the middle of its inner face, moved outwards-down by t
        r = NEST_POCKET + NEST_RISE / 2 + t / math.sqrt(2.0)
        z = NEST_RISE / 2 - t / math.sqrt(2.0)
        length = NEST_POCKET + NEST_RISE + 0.004
        s45 = math.sin(math.pi / 8)
        c45 = math.cos(math.pi / 8)
        halves, offs, orns = [], [], []
        # +y and -y plates: rotated about x; +x and -x plates: rotated about y
        for pos, orn, half in (((0, r, z), (s45, 0, 0, c45), (length, slope / 2, t)),
                               ((0, -r, z), (-s45, 0, 0, c45), (length, slope / 2, t)),
                               ((r, 0, z), (0, -s45, 0, c45), (slope / 2, length, t)),
                               ((-r, 0, z), (0, s45, 0, c45), (slope / 2, length, t))):
            halves.append(half)
            offs.append(pos)
            orns.append(orn)
        col = self._p(p.createCollisionShapeArray, [p.GEOM_BOX] * 4, halfExtents=halves,
                      collisionFramePositions=offs, collisionFrameOrientations=orns)
        vis = self._p(p.createVisualShapeArray, [p.GEOM_BOX] * 4, halfExtents=halves, visualFramePositions=offs,
                      visualFrameOrientations=orns, rgbaColors=[(0.5, 0.5, 0.6, 1)] * 4)
        return self._p(p.createMultiBody, 0, col, vis, basePosition=base)

    # -- robot --------------------------------------------------------------------
    def mount_pose(self):
        ls = self._p(p.getLinkState, self.robot, self.ft_joint, computeForwardKinematics=True)
        pos, orn = ls[4], ls[5]
        m = self._p(p.getMatrixFromQuaternion, orn)
        return (pos[0] - 0.03 * m[2], pos[1] - 0.03 * m[5], pos[2] - 0.03 * m[8]), orn

    def joints(self) -> tuple[float, float, float, float]:
        states = self._p(p.getJointStates, self.robot, [0, 1, 2, 3])
        return tuple(s[0] for s in states)

    def position(self) -> list[float]:
        """Measured mount point ``[x, y, z, q]`` (forward kinematics of the joints)."""
        return list(fk(*self.joints()))

    def _hold_joints(self, targets) -> None:
        self._p(p.setJointMotorControlArray, self.robot, [0, 1, 2, 3], p.POSITION_CONTROL,
                targetPositions=list(targets), forces=list(JOINT_FORCES),
                positionGains=[0.4, 0.4, 0.8, 1.0])
        self.commanded = list(targets)

    def teleport(self, x: float, y: float, z: float, q: float = 0.0) -> None:
        """Put the robot (and what it holds) at a mount point without moving through space."""
        t = ik(x, y, z, q)
        for j, v in enumerate(t):
            self._p(p.resetJointState, self.robot, j, v, 0.0)
        self._hold_joints(t)
        if self.tool_on_wrist:
            b = self.tools[self.tool_on_wrist]
            pos, orn = self.mount_pose()
            self._p(p.resetBasePositionAndOrientation, b, pos, orn)
            self._p(p.resetBaseVelocity, b, (0, 0, 0), (0, 0, 0))
            if self.grasped is not None:
                self._p(p.resetBasePositionAndOrientation, self.grasped, *self._grasp_pose())
                self._p(p.resetBaseVelocity, self.grasped, (0, 0, 0), (0, 0, 0))

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the cell was built (steps run x time step)."""
        return self.steps_run * self.dt

    @property
    def scene_time(self) -> float:
        """Simulated seconds since the scene's last :meth:`reset` (the clock of a plan run)."""
        return (self.steps_run - self._reset_at) * self.dt

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            self._p(p.stepSimulation)
            self.steps_run += 1
            if self.gui:
                time.sleep(self.dt)  # real time, so that a person can follow

    def advance_sample(self) -> None:
        """Run the world for one sensor sample and log the contacts it made.

        One sample is ``steps_per_sample`` physics steps; then the per-sample
        world changes (:meth:`advance_world`) and the contact log. Every motion
        a controller commands advances the world by this tick, and every device
        action in progress (:mod:`cell.sim.devices`) advances with it.
        """
        self.step(self.steps_per_sample)
        self.advance_world(self.sample_index)
        self.contact_log.extend(self.contacts(self.sample_index))
        self.sample_index += 1
        self.devices.advance()

    def put_part_in_feeder(self, offset: tuple[float, float] = (0.0, 0.0)) -> None:
        """Put the part on feeder-1's nest, ``offset`` (m, cell x/y) off its centre, at once."""
        fx, fy = FEEDERS["feeder-1"]
        self._p(p.resetBasePositionAndOrientation, self.part,
                (fx + offset[0], fy + offset[1], FEEDER_TOP + PART_HALF[2] + 0.0005), (0, 0, 0, 1))

    # -- episodes -----------------------------------------------------------------
    def reseed(self, seed) -> None:
        """Restart the random stream (sensor noise and offsets, provocation
        draws) from ``seed`` (an int or a sequence of ints), so that what
        follows does not depend on what the cell did before."""
        self.rng = np.random.default_rng(seed)

    def reset(self) -> None:
        """Back to the initial scene (restoreState, no reloading), faults kept."""
        self.release()
        if self.tool_on_wrist != "gripper-1":
            self._detach_tool()
        self._p(p.restoreState, self._state)
        for ob in self.obstacles:
            self.park(ob)
        if self.tool_on_wrist != "gripper-1":
            self._attach_tool("gripper-1")
        self._settle_tools()
        self._set_fingers("gripper-1", FINGER_OPEN)
        self._hold_joints(self.joints())
        self.fingers_closed = False
        self.feeder_part = {"feeder-1": True, "feeder-2": True}
        self.feeder_stock = {"feeder-1": 20, "feeder-2": 20}
        self.feeder_problem = {"feeder-1": False, "feeder-2": False}
        self.feeder_refill_at: dict[str, float] = {}   # feeder -> sim time its supply refills it
        self.jig_present = True
        self.part_lost = False
        self.last_part_offset = (0.0, 0.0)
        self.contact_log: list[ContactEvent] = []
        # (sample index, contacts logged) after each move the low-level monitor stopped
        # and its hold: what a node run is labelled from, before any motion that follows
        self.stops: list[tuple[int, int]] = []
        self.sample_index = 0
        self._prev_momentum = None
        self._ft_now = np.zeros(6)
        self.ft_offset = self.new_ft_offset(self.rng)
        self.speed = 1.0
        self.acceleration = 1.0
        self.output = 0
        self.active_obstacle: Obstacle | None = None
        self.obstacle_path = None
        self.slip_at: int | None = None
        self.monitor.reset()
        self.devices.reset()
        self._reset_at = self.steps_run
        self.server.errors.clear()
        self._p(p.resetBasePositionAndOrientation, self.part, PARK, (0, 0, 0, 1))
        self._p(p.resetBasePositionAndOrientation, self.defective_part, (PARK[0], PARK[1] + 0.5, PARK[2]), (0, 0, 0, 1))

    def advance_world(self, sample: int) -> None:
        """Per-sample world changes: a moving object's hand, slippage, the grip."""
        if self.active_obstacle is not None and self.obstacle_path is not None:
            start, vel, force = self.obstacle_path
            if np.any(vel):
                t = (sample + 1) * self.steps_per_sample * self.dt
                pos = start + vel * t
                self._p(p.changeConstraint, self.active_obstacle.cid, jointChildPivot=tuple(pos), maxForce=force)
        if self.slip_at is not None and sample >= self.slip_at and self._grasp_cid is not None:
            self._grasp_force = 0.5
            self._p(p.changeConstraint, self._grasp_cid, maxForce=0.5)
            rel, _ = self._relative_pose()
            if rel[2] - self._grasp_rel[0][2] < -0.005:
                # the fingers no longer hold it: it drops
                self.release()
                self.part_lost = True
        self.update_grip()

    def ground_truth(self) -> dict[str, Any]:
        """The paper's attributes for the last operation (see :mod:`cell.sim.labels`)."""
        return dict(self.last_truth)

    def bind(self, frames, operational: str = "operational_server", monitor: str = "low_level_monitor") -> None:
        """Bind this cell's servers to a :class:`~cell.frames.FrameSystem`."""
        frames.bind(operational, self.server)
        frames.bind(monitor, self.monitor)

    def snapshot(self, path: str, width: int = 640, height: int = 480) -> None:
        """Write a PNG picture of the cell (TinyRenderer, works headless)."""
        write_png(self, path, width, height)

    def close(self) -> None:
        if not self._closed:
            p.disconnect(physicsClientId=self.client)
            self._closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:
            pass
