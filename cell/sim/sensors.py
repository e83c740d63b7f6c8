"""The simulated cell's sensors: the six-axis force/torque sensor and the discrete sensors of §V-A.

The F/T sensor sits between flange and tool adapter. Its noiseless reading is
the free-body balance of the load it carries (:meth:`Sensors.ft_true`); a
sample adds a per-episode offset and noise like those of the UCI recordings
and clips at the sensor's range (:meth:`Sensors.read_ft`). The contacts that
load it are logged as :class:`ContactEvent` (what the truth labeller reads).
The discrete sensors (gripper state, tool attached, tool in place, part in
feeder, feeder stock and problem, jig present) are read with
:meth:`Sensors.discrete`; a ``sensor-stuck`` fault pins one.

:class:`Sensors` is a part of :class:`~cell.sim.scene.SimCell`; it reads the
scene's bodies and holds no state of its own beyond the last reading.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .bullet import p
from .geometry import TOOL_PLACE_TOP, TOOL_PLACES

__all__ = ["Sensors", "ContactEvent", "FT_LIMIT"]

# per-episode offsets and noise like those of the UCI recordings
FT_OFFSET_MEAN = np.array([-2.0, 1.0, 0.0, 0.5, -0.5, 0.0])
FT_OFFSET_STD = np.array([1.5, 1.0, 2.0, 0.3, 0.3, 0.1])
FT_NOISE_STD = np.array([1.0, 0.8, 2.5, 0.25, 0.25, 0.1])
#: the sensor's range (N, N·m): a reading clips there (a saturated signal)
FT_LIMIT = np.array([3000.0, 3000.0, 4000.0, 300.0, 300.0, 300.0])


def _cross(a, b) -> np.ndarray:
    """3-vector cross product (numpy's is slow for single small vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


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


class Sensors:
    """The sensing part of :class:`~cell.sim.scene.SimCell` (see the module doc)."""

    def new_ft_offset(self, rng: np.random.Generator) -> np.ndarray:
        """Draw the sensor's offset for a new episode."""
        return FT_OFFSET_MEAN + rng.normal(0.0, 1.0, 6) * FT_OFFSET_STD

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
