"""The grippers: the tool magazine's latches, the tool on the wrist, its fingers and the grasp.

Three grippers (``TOOLS``, scaled copies of one URDF) wait in the tool
magazine, each held 3 mm above its place by a latch constraint. The tool on
the wrist hangs on the F/T sensor's link by a fixed constraint. A grasp is a
constraint between the tool and the part, as strong as the fingers' friction:
a push moves the part in the fingers, where it stays (:meth:`Gripper.update_grip`),
or pushes it out, and it falls (the part is lost).

:class:`Gripper` is a part of :class:`~cell.sim.scene.SimCell`.
"""
from __future__ import annotations

import math

import numpy as np

from .bullet import p
from .geometry import (FINGER_CLAMP, FINGER_OPEN, PALM_GAP, PART_BELOW_TIPS, PART_HALF, TOOL_LENGTH,
                       TOOL_PLACE_TOP, TOOL_PLACES, TOOL_SCALE)

__all__ = ["Gripper"]


class Gripper:
    """The tool-handling part of :class:`~cell.sim.scene.SimCell` (see the module doc)."""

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

    def tips_below_mount(self) -> float:
        return TOOL_LENGTH * TOOL_SCALE.get(self.tool_on_wrist or "gripper-1", 1.0)

    def _grasp_pose(self):
        pos, orn = self.mount_pose()
        z = pos[2] - self.tips_below_mount() - PART_BELOW_TIPS + PART_HALF[2]
        return (pos[0], pos[1], z), orn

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

    def part_between_fingers(self) -> int | None:
        """The part (good or defective) standing between the open fingers, if any:
        what a close command grasps."""
        mount, _ = self.mount_pose()
        tips = mount[2] - self.tips_below_mount()
        for body in (self.part, self.defective_part):
            pos = self._p(p.getBasePositionAndOrientation, body)[0]
            if math.hypot(pos[0] - mount[0], pos[1] - mount[1]) < 0.02 and tips - 0.02 < pos[2] < tips + 0.07:
                return body
        return None
