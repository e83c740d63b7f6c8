"""Geometry of the simulated B-LEARN cell: its dimensions and the SCARA's kinematics.

The lowest module of :mod:`cell.sim`: every other one takes its numbers from
here, and it imports nothing of the simulation (nor pybullet).

Metres, cell frame = robot base frame, z up. Positions commanded to the robot
are of the *tool mount point* (the bottom of the tool adapter, on the quill
axis) ``[x, y, z, q]`` with ``q`` the tool's yaw. The tool frame has +x its
front, +y its left, -z its bottom (paper Fig. 18); at ``q = 0`` it is aligned
with the cell frame.
"""
from __future__ import annotations

import math

__all__ = ["ik", "fk"]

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

OBJECT_SIZES = {"small": (0.012, 0.015, 0.018), "large": (0.03, 0.036, 0.042)}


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
