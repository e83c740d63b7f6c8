"""The simulated B-LEARN assembly cell (paper §V-A) in PyBullet.

One SCARA robot with a six-axis force/torque sensor between flange and tool
adapter, three grippers in a tool magazine of three places, two feeders, a
fixture with a jig, the part, and a pool of foreign objects used to provoke
external exceptions. DIRECT mode by default (headless, deterministic); ``gui=True``
opens a window for a person to watch.

Geometry (metres, cell frame = robot base frame, z up). Positions commanded to
the robot are of the *tool mount point* (the bottom of the tool adapter, on
the quill axis) ``[x, y, z, q]`` with ``q`` the tool's yaw. The tool frame has
+x its front, +y its left, -z its bottom (paper Fig. 18); at ``q = 0`` it is
aligned with the cell frame.

Between episodes the scene is reset with ``restoreState`` (no URDF reloads),
which keeps training fast.

Faults of the cell's devices are injected with :meth:`SimCell.inject_fault`
(see ``FAULT_KINDS``); external exceptions are armed with
:meth:`SimCell.provoke` (see :mod:`cell.sim.provoke`).
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from kb.model import CHANNELS


class _QuietStdout:
    """Silence C-level stderr while pybullet loads and connects: it prints a
    build-time banner there that means nothing to a user of the CLI."""

    def __enter__(self):
        import os
        import sys

        self._fd = self._saved = None
        try:
            fd = sys.stderr.fileno()
        except (AttributeError, OSError, ValueError):
            return self
        sys.stderr.flush()
        self._fd, self._saved = fd, os.dup(fd)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, fd)
        os.close(devnull)
        return self

    def __exit__(self, *exc):
        import os

        if self._fd is None:
            return False
        try:
            import ctypes
            ctypes.CDLL(None).fflush(None)
        except (OSError, AttributeError):
            pass
        os.dup2(self._saved, self._fd)
        os.close(self._saved)
        return False


def _import_pybullet():
    with _QuietStdout():
        import pybullet
    return pybullet


p = _import_pybullet()

__all__ = ["SimCell", "FAULT_KINDS", "CHANNELS", "ik", "fk"]

log = logging.getLogger(__name__)

DT = 1.0 / 240.0
STEPS_PER_SAMPLE = 4            # F/T sampled at 60 Hz

# SCARA kinematics (must match urdf/scara.urdf)
L1, L2 = 0.35, 0.30
MOUNT_Z0 = 0.445                # tool mount point height at quill displacement 0
QUILL_RANGE = (-0.40, 0.0)
JOINT_FORCES = (400.0, 300.0, 2200.0, 200.0)
TOOL_LENGTH = 0.13              # mount point to finger tips, gripper-1
FINGER_OPEN, FINGER_CLAMP, FINGER_CLOSED = 0.045, 0.0255, 0.006

PART_HALF = (0.02, 0.02, 0.039)       # its top sits 2 mm under the palm when grasped
DEFECTIVE_HALF = (0.031, 0.031, 0.039)
PART_MASS = 0.6
PALM_GAP = 0.002                # between the grasped part's top and the palm
PART_BELOW_TIPS = 0.01          # the grasped part sticks out below the fingers

FEEDERS = {"feeder-1": (0.40, 0.30), "feeder-2": (0.40, -0.30)}
FEEDER_TOP = 0.10
FIXTURE_XY = (0.55, 0.0)
FIXTURE_TOP = 0.08
JIG_FLOOR = 0.09                # top of the jig plate, where the part is placed
JIG_POCKET = 0.025              # half width of the pocket (part half width 0.02)
# The positioning device of Fig. 3 stands on feeder 2: a nest whose four walls slope at 45
# degrees down to a pocket 2.5 mm wider than the part on each side. A part released above
# it, tilted or off centre in the fingers, slides down the slopes and comes to rest flat in
# the pocket, so its position is known to the pocket's clearance; its height is then
# calibrated by touching its top (cellport's calibrate-position). The slopes stay below
# the open fingers (inner faces 40 mm off the axis) and below the finger tips at grasp height.
POSITIONING_DEVICE = "feeder-2"
NEST_POCKET = 0.0225            # half width of the pocket floor (part half width 0.02)
NEST_RISE = 0.012               # height of the slopes above the feeder top
TOOL_PLACES = {"tool-place-1": (-0.15, 0.45), "tool-place-2": (0.0, 0.47), "tool-place-3": (0.15, 0.45)}
TOOL_PLACE_TOP = 0.20
TOOLS = ("gripper-1", "gripper-2", "gripper-3")
TOOL_SCALE = {"gripper-1": 1.0, "gripper-2": 1.12, "gripper-3": 1.3}
PARK = (3.0, 3.0, 0.5)

# sensor: per-episode offsets and noise like those of the UCI recordings
FT_OFFSET_MEAN = np.array([-2.0, 1.0, 0.0, 0.5, -0.5, 0.0])
FT_OFFSET_STD = np.array([1.5, 1.0, 2.0, 0.3, 0.3, 0.1])
FT_NOISE_STD = np.array([1.0, 0.8, 2.5, 0.25, 0.25, 0.1])
FT_LIMIT = np.array([3000.0, 3000.0, 4000.0, 300.0, 300.0, 300.0])

FAULT_KINDS = (
    "controller-not-answering", "controller-late", "connection-lost",
    "ft-dropout", "ft-frozen", "ft-saturated", "ft-nan",
    "sensor-stuck", "gripper-not-closing",
)

OBJECT_SIZES = {"small": (0.012, 0.015, 0.018), "large": (0.03, 0.036, 0.042)}


def _cross(a, b) -> np.ndarray:
    """3-vector cross product (numpy's is slow for single small vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _urdf(name: str) -> str:
    return str(Path(str(resources.files("cell.sim") / "urdf" / name)))


def ik(x: float, y: float, z: float, q: float, elbow: float = 1.0) -> tuple[float, float, float, float]:
    """Joint positions (shoulder, elbow, quill, wrist) for mount point ``x, y, z`` and yaw ``q``.

    >>> [round(v, 4) for v in fk(*ik(0.4, 0.3, 0.25, 0.0))]
    [0.4, 0.3, 0.25, 0.0]
    """
    r2 = x * x + y * y
    c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if not -1.0 <= c2 <= 1.0:
        raise ValueError(f"position ({x:.3f}, {y:.3f}) is out of the robot's reach")
    t2 = elbow * math.acos(c2)
    t1 = math.atan2(y, x) - math.atan2(L2 * math.sin(t2), L1 + L2 * math.cos(t2))
    d = z - MOUNT_Z0
    if not QUILL_RANGE[0] - 1e-9 <= d <= QUILL_RANGE[1] + 1e-9:
        raise ValueError(f"height {z:.3f} is out of the quill's stroke")
    t4 = q - t1 - t2
    return t1, t2, d, t4


def fk(t1: float, t2: float, d: float, t4: float) -> tuple[float, float, float, float]:
    """Mount point ``x, y, z, q`` of joint positions (the inverse of :func:`ik`)."""
    x = L1 * math.cos(t1) + L2 * math.cos(t1 + t2)
    y = L1 * math.sin(t1) + L2 * math.sin(t1 + t2)
    return x, y, MOUNT_Z0 + d, t1 + t2 + t4


@dataclass
class ContactEvent:
    """One contact of a robot-side body with something foreign, at one sample."""

    sample: int
    body: str            # part, tool, tool_tubes, left_finger, right_finger, arm
    other: str           # object-k, jig, fixture, feeder-1, ...
    position: tuple      # world
    local: tuple         # in the frame of the touched robot-side body (tool frame for the gripper)
    normal: tuple        # world, pointing from the other body onto the robot-side body
    force: float


@dataclass
class Obstacle:
    body: int
    half: float
    size: str
    cid: int
    name: str


@dataclass
class FaultState:
    kinds: dict[str, dict[str, Any]] = field(default_factory=dict)

    def active(self, kind: str) -> dict[str, Any] | None:
        return self.kinds.get(kind)


class SimCell:
    """The PyBullet scene of the B-LEARN cell, with its two servers.

    ``server`` is the :class:`~cell.sim.server.OperationalServer`, ``monitor``
    the :class:`~cell.sim.llm.LowLevelMonitor`; bind them to a frame system
    with :meth:`bind`.

    >>> sim = SimCell(seed=1)
    >>> sim.server.request("READ_INPUT", sensor="tool-attached")["value"]
    'gripper-1'
    >>> sim.close()
    """

    def __init__(self, seed: int = 0, gui: bool = False, *, dt: float = DT,
                 steps_per_sample: int = STEPS_PER_SAMPLE) -> None:
        from .llm import LowLevelMonitor
        from .server import OperationalServer

        self.seed = seed
        self.gui = gui
        self.dt = dt
        self.steps_per_sample = steps_per_sample
        self.rng = np.random.default_rng(seed)
        with _QuietStdout():
            self.client = p.connect(p.GUI if gui else p.DIRECT)
        self._closed = False
        self.steps_run = 0
        self.link_wait_s = 0.0          # simulated seconds clients waited on the servers' link faults
        self._mass_cache: dict[int, list[float]] = {}
        self._prev_momentum = None
        self._ft_now = np.zeros(6)
        self.faults = FaultState()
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

    def _settle_tools(self) -> None:
        """Put every tool not on the wrist in its place, held by the place's latch.

        The latch is a fixed constraint 3 mm above the place: no resting
        contacts, no finger motors, which keeps the idle tools cheap to simulate.
        """
        for tool, b in self.tools.items():
            if tool == self.tool_on_wrist:
                continue
            x, y = TOOL_PLACES[self.tool_home[tool]]
            pos = (x, y, TOOL_PLACE_TOP + 0.06 * TOOL_SCALE[tool] + 0.003)
            self._p(p.resetBasePositionAndOrientation, b, pos, (0, 0, 0, 1))
            self._p(p.resetBaseVelocity, b, (0, 0, 0), (0, 0, 0))
            for j in (1, 2):
                self._p(p.resetJointState, b, j, FINGER_OPEN * TOOL_SCALE[tool], 0.0)
                self._p(p.setJointMotorControl2, b, j, p.VELOCITY_CONTROL, force=0)
            if tool not in self._latches:
                self._latches[tool] = self._p(p.createConstraint, b, -1, -1, -1, p.JOINT_FIXED, (0, 0, 0), (0, 0, 0), pos)
            self._p(p.changeConstraint, self._latches[tool], jointChildPivot=pos, maxForce=5000)

    def _unlatch(self, tool: str) -> None:
        cid = self._latches.pop(tool, None)
        if cid is not None:
            self._p(p.removeConstraint, cid)

    def _set_fingers(self, tool: str, opening: float) -> None:
        b = self.tools[tool]
        s = TOOL_SCALE[tool]
        self._p(p.setJointMotorControlArray, b, [1, 2], p.POSITION_CONTROL,
                targetPositions=[opening * s, opening * s], forces=[80, 80])

    def _attach_tool(self, tool: str) -> None:
        if self._tool_cid is not None:
            self._p(p.removeConstraint, self._tool_cid)
            self._tool_cid = None
        b = self.tools[tool]
        self._unlatch(tool)
        pos, orn = self.mount_pose()
        self._p(p.resetBasePositionAndOrientation, b, pos, orn)
        self._p(p.resetBaseVelocity, b, (0, 0, 0), (0, 0, 0))
        # pivots are given in the bodies' centre-of-mass frames: this puts the
        # tool's base frame on the mount point (adapter bottom)
        cid = self._p(p.createConstraint, self.robot, self.ft_joint, b, -1, p.JOINT_FIXED,
                      (0, 0, 0), (0, 0, -0.015), (0, 0, 0))
        self._p(p.changeConstraint, cid, maxForce=20000)
        self._tool_cid = cid
        self.tool_on_wrist = tool

    def _detach_tool(self) -> None:
        if self._tool_cid is not None:
            self._p(p.removeConstraint, self._tool_cid)
        self._tool_cid = None
        self.tool_on_wrist = None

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

    def tips_below_mount(self) -> float:
        return TOOL_LENGTH * TOOL_SCALE.get(self.tool_on_wrist or "gripper-1", 1.0)

    def _grasp_pose(self):
        pos, orn = self.mount_pose()
        z = pos[2] - self.tips_below_mount() - PART_BELOW_TIPS + PART_HALF[2]
        return (pos[0], pos[1], z), orn

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the cell was built (steps run x time step)."""
        return self.steps_run * self.dt

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            self._p(p.stepSimulation)
            self.steps_run += 1
            if self.gui:
                time.sleep(self.dt)  # real time, so that a person can follow

    # -- grasping -----------------------------------------------------------------
    def grasp(self, body: int | None = None, max_force: float = 250.0) -> None:
        """Hold ``body`` (default: the part) between the fingers of the tool on the wrist."""
        body = self.part if body is None else body
        self.release()
        tool = self.tools[self.tool_on_wrist]
        pos, orn = self._grasp_pose()
        self._p(p.resetBasePositionAndOrientation, body, pos, orn)
        self._p(p.resetBaseVelocity, body, (0, 0, 0), (0, 0, 0))
        tpos, torn = self._p(p.getBasePositionAndOrientation, tool)
        inv = self._p(p.invertTransform, tpos, torn)
        rel, relo = self._p(p.multiplyTransforms, inv[0], inv[1], pos, orn)
        cid = self._p(p.createConstraint, tool, -1, body, -1, p.JOINT_FIXED, (0, 0, 0), rel, (0, 0, 0),
                      parentFrameOrientation=relo)
        self._p(p.changeConstraint, cid, maxForce=max_force)
        self._grasp_cid = cid
        self.grasped = body
        self._grasp_rel = (rel, relo)
        self._anchor_rel = (rel, relo)
        self._grasp_force = max_force
        self._set_fingers(self.tool_on_wrist, FINGER_CLAMP)
        for f in (1, 2):
            self._p(p.setCollisionFilterPair, tool, body, f, -1, 0)

    def release(self) -> None:
        if self._grasp_cid is not None:
            self._p(p.removeConstraint, self._grasp_cid)
            tool = self.tools.get(self.tool_on_wrist) if self.tool_on_wrist else None
            if tool is not None and self.grasped is not None:
                for f in (1, 2):
                    self._p(p.setCollisionFilterPair, tool, self.grasped, f, -1, 1)
        self._grasp_cid = None
        self.grasped = None

    def _relative_pose(self):
        tool = self.tools[self.tool_on_wrist]
        tpos, torn = self._p(p.getBasePositionAndOrientation, tool)
        bpos, born = self._p(p.getBasePositionAndOrientation, self.grasped)
        inv = self._p(p.invertTransform, tpos, torn)
        return self._p(p.multiplyTransforms, inv[0], inv[1], bpos, born)

    def part_in_gripper(self, reference=None) -> tuple[float, float]:
        """(displacement m, rotation rad) of the grasped part from where it was grasped."""
        if self.grasped is None:
            return math.inf, math.inf
        ref = self._grasp_rel if reference is None else reference
        rel, relo = self._relative_pose()
        d = float(np.linalg.norm(np.subtract(rel, ref[0])))
        dq = self._p(p.getDifferenceQuaternion, ref[1], relo)
        ang = 2 * math.acos(min(1.0, abs(dq[3])))
        return d, ang

    def _offset(self, rel, relo, reference) -> tuple[float, float]:
        d = math.dist(rel, reference[0])
        dq = self._p(p.getDifferenceQuaternion, reference[1], relo)
        return d, 2 * math.acos(min(1.0, abs(dq[3])))

    def update_grip(self) -> None:
        """The fingers hold the part by friction: where a push moved it, it stays;
        pushed out of the fingers, it falls (part lost)."""
        if self.grasped is None:
            return
        rel, relo = self._relative_pose()
        d, ang = self._offset(rel, relo, self._grasp_rel)
        base = self._grasp_rel[0]
        sx, sy, sz = rel[0] - base[0], rel[1] - base[1], rel[2] - base[2]
        # pushed up, the part stops against the palm; sideways or down it leaves the fingers
        if math.hypot(sx, sy) > 0.015 or sz < -0.02 or ang > 0.5:
            self.last_part_offset = (d, ang)
            self.release()
            self.part_lost = True
            return
        da, aa = self._offset(rel, relo, self._anchor_rel)
        if da > 0.0015 or aa > 0.02:
            tool = self.tools[self.tool_on_wrist]
            rel = list(rel)
            force = self._grasp_force
            top = base[2] + PALM_GAP
            if rel[2] >= top:
                # pushed up against the palm: the palm stops it, rigidly
                rel[2] = top
                force = 20000.0
            self._p(p.removeConstraint, self._grasp_cid)
            cid = self._p(p.createConstraint, tool, -1, self.grasped, -1, p.JOINT_FIXED, (0, 0, 0), rel, (0, 0, 0),
                          parentFrameOrientation=relo)
            self._p(p.changeConstraint, cid, maxForce=force)
            self._grasp_cid = cid
            self._anchor_rel = (rel, relo)

    # -- sensing ------------------------------------------------------------------
    def ft_true(self) -> np.ndarray:
        """The sensor's noiseless reading (N, N·m) in the sensor frame.

        The sensor sits between flange and tool adapter, so it carries the tool
        and whatever the tool holds. Its reading is computed from the free-body
        balance of that load (gravity, inertia, every contact on tool, fingers,
        tubes and grasped part): the tool is a separate body fixed to the
        adapter by a constraint, whose solver drift would otherwise show up as
        a force proportional to speed. Sign convention of the UCI recordings:
        the tool's weight reads as +Fz; a push up on the tool makes Fz negative.
        """
        return self._ft_now.copy()

    def _free_body(self, contacts_force: np.ndarray, contacts_torque: np.ndarray, ls=None) -> np.ndarray:
        """Update the noiseless reading from this sample's contact load about the sensor."""
        if self.tool_on_wrist is None:
            self._ft_now = np.zeros(6)
            return self._ft_now
        tool = self.tools[self.tool_on_wrist]
        bodies = [tool] + ([self.grasped] if self.grasped is not None else [])
        masses, coms, vels = [], [], []
        for b in bodies:
            m, com, v = self._body_mass_com_vel(b)
            masses.extend(m)
            coms.extend(com)
            vels.extend(v)
        masses = np.array(masses)
        coms = np.array(coms)
        vels = np.array(vels)
        m_tot = masses.sum()
        com = (masses[:, None] * coms).sum(axis=0) / m_tot
        mom = (masses[:, None] * vels).sum(axis=0)
        sample_dt = self.dt * self.steps_per_sample
        acc = (mom - self._prev_momentum) / (m_tot * sample_dt) if self._prev_momentum is not None else np.zeros(3)
        self._prev_momentum = mom
        if ls is None:
            ls = self._p(p.getLinkState, self.robot, self.ft_joint, computeForwardKinematics=True)
        r_s = np.array(ls[4])
        g = np.array([0.0, 0.0, -9.81])
        f_ext = contacts_force + m_tot * g
        t_ext = contacts_torque + _cross(com - r_s, m_tot * g)
        f_s = m_tot * acc - f_ext
        t_s = _cross(com - r_s, m_tot * acc) - t_ext
        rot = np.array(self._p(p.getMatrixFromQuaternion, ls[5])).reshape(3, 3)
        self._ft_now = np.concatenate([rot.T @ f_s, rot.T @ t_s])
        return self._ft_now

    def _body_mass_com_vel(self, body: int):
        cache = self._mass_cache.get(body)
        if cache is None:
            n = self._p(p.getNumJoints, body)
            cache = [self._p(p.getDynamicsInfo, body, j)[0] for j in range(-1, n)]
            self._mass_cache[body] = cache
        pos, _ = self._p(p.getBasePositionAndOrientation, body)
        lin, _ = self._p(p.getBaseVelocity, body)
        # the links of a tool move with its base; its base stands for all of them
        return [sum(cache)], [np.array(pos)], [np.array(lin)]

    def read_ft(self) -> np.ndarray:
        """One sensor sample: true load + offset + noise, rounded as the sensor's counts."""
        raw = self.ft_true() + self.ft_offset + self.rng.normal(0.0, 1.0, 6) * FT_NOISE_STD
        raw = np.clip(raw, -FT_LIMIT, FT_LIMIT)
        return np.concatenate([np.round(raw[:3]), np.round(raw[3:], 2)])

    def discrete(self, sensor: str, device: str | None = None) -> Any:
        """A discrete sensor of §V-A (names of the shared vocabulary)."""
        dev = device.replace("_", "-") if isinstance(device, str) else device
        stuck = self.faults.active("sensor-stuck")
        if stuck and stuck.get("sensor") == sensor and stuck.get("device") in (None, dev):
            return stuck.get("value")
        if sensor == "gripper-state":
            tool = dev or self.tool_on_wrist
            if tool not in self.tools:
                return "open"
            if tool == self.tool_on_wrist and self.grasped is not None and self.fingers_closed:
                return "clamping"
            return "closed" if (tool == self.tool_on_wrist and self.fingers_closed) else "open"
        if sensor == "tool-attached":
            return self.tool_on_wrist or "none"
        if sensor == "tool-in-place":
            place = dev or "tool-place-1"
            return self._tool_in_place(place)
        if sensor.startswith("tool-in-place-"):
            return self._tool_in_place("tool-place-" + sensor.rsplit("-", 1)[1])
        if sensor == "part-in-feeder":
            return bool(self.feeder_part.get(dev or "feeder-1"))
        if sensor == "feeder-stock":
            return self.feeder_stock.get(dev or "feeder-1", 0) > 0
        if sensor == "feeder-problem":
            return bool(self.feeder_problem.get(dev or "feeder-1"))
        if sensor == "jig-present":
            return self.jig_present
        raise KeyError(f"no discrete sensor '{sensor}'")

    def _tool_in_place(self, place: str) -> bool:
        if place not in TOOL_PLACES:
            raise KeyError(f"no tool place '{place}'")
        x, y = TOOL_PLACES[place]
        for tool, b in self.tools.items():
            if tool == self.tool_on_wrist:
                continue
            pos = self._p(p.getBasePositionAndOrientation, b)[0]
            if abs(pos[0] - x) < 0.03 and abs(pos[1] - y) < 0.03 and abs(pos[2] - TOOL_PLACE_TOP) < 0.15:
                return True
        return False

    def contacts(self, sample: int) -> list[ContactEvent]:
        """Contacts of robot-side bodies (tool, fingers, tubes, grasped part) with
        foreign bodies at this sample; also updates the F/T reading."""
        out: list[ContactEvent] = []
        if self.tool_on_wrist is None:
            self._free_body(np.zeros(3), np.zeros(3))
            return out
        tool = self.tools[self.tool_on_wrist]
        carried = {tool} | ({self.grasped} if self.grasped is not None else set())
        mine = carried | {self.robot}
        tpos, torn = self._p(p.getBasePositionAndOrientation, tool)
        inv = self._p(p.invertTransform, tpos, torn)
        ls = self._p(p.getLinkState, self.robot, self.ft_joint, computeForwardKinematics=True)
        r_s = np.array(ls[4])
        force = np.zeros(3)
        torque = np.zeros(3)
        # the arm's links are not queried: objects are met by the tool and what it holds,
        # and the sensor does not see loads on the arm
        for body in (tool, self.grasped):
            if body is None:
                continue
            for c in self._p(p.getContactPoints, bodyA=body):
                other = c[2]
                if other in mine:
                    continue
                link = c[3]
                # getContactPoints: the normal points from B onto A; A is ours
                f = c[9] * np.array(c[7]) + c[10] * np.array(c[11]) + c[12] * np.array(c[13])
                force += f
                torque += _cross(np.array(c[5]) - r_s, f)
                if body == tool:
                    where = {-1: "tool", 0: "tool_tubes", 1: "left_finger", 2: "right_finger"}.get(link, "tool")
                else:
                    where = "part"
                local = self._p(p.multiplyTransforms, inv[0], inv[1], c[5], (0, 0, 0, 1))[0]
                out.append(ContactEvent(sample, where, self.names.get(other, str(other)), tuple(c[5]),
                                        tuple(local), tuple(c[7]), float(c[9])))
        self._free_body(force, torque, ls)
        return out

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
        self.ft_offset = FT_OFFSET_MEAN + self.rng.normal(0.0, 1.0, 6) * FT_OFFSET_STD
        self.speed = 1.0
        self.acceleration = 1.0
        self.output = 0
        self.active_obstacle: Obstacle | None = None
        self.obstacle_path = None
        self.slip_at: int | None = None
        self.monitor.reset()
        self.server.errors.clear()
        self._p(p.resetBasePositionAndOrientation, self.part, PARK, (0, 0, 0, 1))
        self._p(p.resetBasePositionAndOrientation, self.defective_part, (PARK[0], PARK[1] + 0.5, PARK[2]), (0, 0, 0, 1))

    def park(self, ob: Obstacle) -> None:
        k = self.obstacles.index(ob)
        pos = (PARK[0] + 0.3 * k, PARK[1] - 1.0, PARK[2])
        self._p(p.resetBasePositionAndOrientation, ob.body, pos, (0, 0, 0, 1))
        self._p(p.resetBaseVelocity, ob.body, (0, 0, 0), (0, 0, 0))
        self._p(p.changeConstraint, ob.cid, jointChildPivot=pos, maxForce=1000)

    def place_obstacle(self, ob: Obstacle, pos, *, hold_force: float, stiffness: float | None,
                       damping: float | None, mass: float, velocity=(0.0, 0.0, 0.0)) -> None:
        self._p(p.resetBasePositionAndOrientation, ob.body, pos, (0, 0, 0, 1))
        self._p(p.resetBaseVelocity, ob.body, velocity, (0, 0, 0))
        self._p(p.changeDynamics, ob.body, -1, mass=mass, lateralFriction=0.5)
        if stiffness is not None:
            self._p(p.changeDynamics, ob.body, -1, contactStiffness=stiffness, contactDamping=damping)
        self._p(p.changeConstraint, ob.cid, jointChildPivot=pos, maxForce=hold_force)
        self.active_obstacle = ob
        self.obstacle_path = (np.array(pos, dtype=float), np.array(velocity, dtype=float), hold_force)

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

    def provoke(self, kind: str, **params: Any) -> None:
        """Arm a provoked error for the next operation (see :mod:`cell.sim.provoke`)."""
        from .provoke import Provocation

        self.provocation = Provocation.make(kind, **params)

    # -- provocations for a supervised run (the trainer's hand in the cell) -------------
    def present_part(self, offset: tuple[float, float] = (0.0, 0.0), feeder: str = "feeder-1") -> None:
        """Put the part on ``feeder``'s nest, ``offset`` (m, cell x/y) off its centre (a
        misplaced part), and let it settle.

        >>> cell = SimCell(seed=0); cell.reset(); cell.present_part()
        >>> cell.discrete("part-in-feeder", "feeder-1")
        True
        >>> cell.close()
        """
        from .training import _part_pose_in_feeder

        if feeder != "feeder-1":
            raise ValueError(f"the simulated cell presents parts in feeder-1 only, not '{feeder}'")
        _part_pose_in_feeder(self, offset)
        self.step(8)

    def supply(self, feeder: str) -> bool:
        """Refill ``feeder`` when its supply is due (a ``feeder-empty`` provocation's
        ``refill_after``); True when it has stock."""
        due = self.feeder_refill_at.get(feeder)
        if due is not None and self.sim_time >= due:
            del self.feeder_refill_at[feeder]
            self.refill(feeder)
        return self.feeder_stock.get(feeder, 0) > 0

    def refill(self, feeder: str = "feeder-1", parts: int = 20) -> None:
        """Put ``parts`` parts in ``feeder``'s stock (the supply, or the operator's hands)."""
        if feeder not in self.feeder_stock:
            raise ValueError(f"no feeder '{feeder}' (known: {', '.join(self.feeder_stock)})")
        self.feeder_stock[feeder] = int(parts)
        self.feeder_refill_at.pop(feeder, None)

    def put_on_wrist(self, tool: str) -> None:
        """Put ``tool`` on the wrist by hand, the others back in their places (the trainer
        leaves a wrong gripper on the robot); the tool sensor then reads ``tool``."""
        if tool not in self.tools:
            raise ValueError(f"unknown tool '{tool}' (known: {', '.join(self.tools)})")
        self._detach_tool()
        self._settle_tools()
        self._attach_tool(tool)
        self._set_fingers(tool, FINGER_OPEN)
        self.fingers_closed = False

    def arm_for_move(self, provocation: Any, target: list[float] | None = None, *, speed: float = 1.0,
                     operation: str = "move") -> dict[str, Any]:
        """Arm a provoked error for the next commanded move (to mount pose ``target``).

        ``provocation`` is a :class:`cell.sim.provoke.Provocation` or a kind name. An
        object is placed (or sent moving) where the planned increments of the move
        from the commanded pose to ``target`` will meet it; ``slippage`` makes the
        part slip a few samples into the move; ``missing-part`` empties the feeder's
        nest; ``feeder-empty`` empties its nest and its stock (``refill_after``: simulated
        seconds until its supply refills it; none: only the operator will); ``misplaced-part`` puts the part off its nest; ``wrong-tool`` puts
        another gripper on the wrist. Returns what was armed (for the trainer's log).
        :meth:`clear_provocations` takes it away again.
        """
        from .provoke import Provocation
        from .training import _arm_object

        prov = Provocation.make(provocation) if isinstance(provocation, str) else provocation
        prov = prov.resolved(self.rng, operation)
        out: dict[str, Any] = {"provoke": prov.kind, "params": prov.as_dict()}
        if prov.is_object:
            if target is None:
                raise ValueError(f"provocation {prov.kind}: the move's target pose is needed")
            start = list(fk(*self.commanded))
            steps = self.server.plan(start, list(target), speed)
            out["object"] = _arm_object(self, prov, steps, self.grasped is not None,
                                        self.dt * self.steps_per_sample, self.tips_below_mount() / TOOL_LENGTH)
        elif prov.kind == "slippage":
            self.slip_at = int(self.rng.integers(2, 8))
        elif prov.kind == "missing-part":
            self.feeder_part["feeder-1"] = False
        elif prov.kind == "feeder-empty":
            feeder = str(prov.params.get("feeder", "feeder-1"))
            if feeder not in self.feeder_stock:
                raise ValueError(f"no feeder '{feeder}' (known: {', '.join(self.feeder_stock)})")
            self.feeder_stock[feeder] = 0
            self.feeder_part[feeder] = False
            refill = prov.params.get("refill_after")
            if refill is not None:
                self.feeder_refill_at[feeder] = self.sim_time + float(refill)
            out["feeder"] = feeder
        elif prov.kind == "misplaced-part":
            self.present_part((float(prov.params.get("dx", 0.028)), float(prov.params.get("dy", 0.0))))
        elif prov.kind == "wrong-tool":
            tool = str(prov.params.get("tool") or next(t for t in self.tools if t != self.tool_on_wrist))
            self.put_on_wrist(tool)
            out["tool"] = tool
        else:
            raise ValueError(f"provocation {prov.kind} cannot be armed for a supervised move")
        return out

    def clear_provocations(self) -> None:
        """Take away what :meth:`arm_for_move` armed that is still there: a provoked object
        is parked (it has passed, or the operator removed it), a pending slip is cancelled."""
        if self.active_obstacle is not None:
            self.park(self.active_obstacle)
            self.active_obstacle = None
            self.obstacle_path = None
        self.slip_at = None

    def inject_fault(self, kind: str, **params: Any) -> None:
        """Switch on a device fault until :meth:`clear_faults` (kinds in ``FAULT_KINDS``).

        ``controller-not-answering``, ``controller-late`` (``delay_s``) and
        ``connection-lost`` act on the operational server's link (``server=
        "monitor"`` for the low-level monitor's); ``ft-dropout``, ``ft-frozen``,
        ``ft-saturated``, ``ft-nan`` corrupt the F/T signal from sample
        ``from_sample`` (default 0) of every move; ``sensor-stuck`` pins a
        discrete sensor (``sensor``, ``value``, optional ``device``);
        ``gripper-not-closing`` makes close commands leave the fingers open.
        """
        if kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault kind '{kind}' (known: {', '.join(FAULT_KINDS)})")
        target = self.monitor if params.get("server") == "monitor" else self.server
        if kind == "controller-not-answering":
            target.faults.not_answering = True
        elif kind == "controller-late":
            target.faults.delay_s = float(params.get("delay_s", 0.05))
        elif kind == "connection-lost":
            target.faults.disconnected = True
        elif kind == "sensor-stuck" and "sensor" not in params:
            raise ValueError("sensor-stuck needs sensor= (and value=)")
        self.faults.kinds[kind] = dict(params)

    def clear_faults(self) -> None:
        self.faults.kinds.clear()
        self.server.faults.clear()
        self.monitor.faults.clear()

    def ground_truth(self) -> dict[str, Any]:
        """The paper's attributes for the last operation (see :mod:`cell.sim.labels`)."""
        return dict(self.last_truth)

    def bind(self, frames, operational: str = "operational_server", monitor: str = "low_level_monitor") -> None:
        """Bind this cell's servers to a :class:`~cell.frames.FrameSystem`."""
        frames.bind(operational, self.server)
        frames.bind(monitor, self.monitor)

    def snapshot(self, path: str, width: int = 640, height: int = 480) -> None:
        """Write a PNG picture of the cell (TinyRenderer, works headless)."""
        import zlib, struct

        view = self._p(p.computeViewMatrix, cameraEyePosition=(1.25, -0.9, 0.9), cameraTargetPosition=(0.25, 0.05, 0.15),
                       cameraUpVector=(0, 0, 1))
        proj = self._p(p.computeProjectionMatrixFOV, fov=50, aspect=width / height, nearVal=0.05, farVal=5.0)
        img = self._p(p.getCameraImage, width, height, view, proj, renderer=p.ER_TINY_RENDERER)
        rgba = np.reshape(np.asarray(img[2], dtype=np.uint8), (height, width, 4))
        rgb = rgba[:, :, :3]
        raw = b"".join(b"\x00" + rgb[r].tobytes() for r in range(height))

        def chunk(tag, data):
            return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

        png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
        png += chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
        Path(path).write_bytes(png)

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
