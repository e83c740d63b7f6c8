"""The cell port's reads through a link that can do more per request (the OPC UA link).

:func:`read_together` reads many frame slots in one request per link
(``link.read_slots``); :func:`ask_snapshot` asks such a link to have a stopped
move's deviation notification carry the move's trace and the sensor readings,
taken beside the controller when it stopped the move, and
:func:`from_snapshot` gives those readings back as :func:`read_together` would.
Over the in-process link none of this applies: the port reads slot by slot.
"""
from __future__ import annotations

from typing import Any, Mapping

from cell.errors import ControllerFault

__all__ = ["SENSOR_SLOTS", "read_together", "ask_snapshot", "from_snapshot"]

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


def read_together(frames: Any, wanted: Mapping[str, tuple[str, str]],
                  requests: Mapping[str, tuple[str, str, dict]] | None = None) -> dict[str, Any]:
    """The slots in ``wanted`` (name -> frame, slot) whose if-read demons go through a link
    that reads many variables in one request (``link.read_slots``, the OPC UA link), read
    in one request per link: name -> the value the demon's read gives, or the
    :class:`~cell.errors.ControllerFault` it would raise. Every read is still a new
    request to the device (nothing is cached); the rest are left to ``frames.get``.
    ``requests`` (name -> server, service, params) go with a link's reads when that
    server is behind the same link (the whole answer, or the fault, under their name)."""
    groups: dict[int, tuple[Any, list]] = {}
    for name, (frame, slot) in wanted.items():
        try:
            res = frames.resolve(frame, slot)
            demon = res.slot.if_read
            link = getattr(frames.server(demon.server), "link", None) if demon is not None else None
        except Exception:  # noqa: BLE001 - no such slot or server: frames.get says why
            continue
        if demon is None or not callable(getattr(link, "read_slots", None)):
            continue
        groups.setdefault(id(link), (link, []))[1].append(
            (name, (demon.server, demon.service, demon.read_params(res.context)), demon))
    for name, (server_name, service, params) in (requests or {}).items() if groups else ():
        link = getattr(frames.servers.get(server_name), "link", None)
        if id(link) in groups:
            groups[id(link)][1].append((name, (server_name, service, dict(params)), None))
    out: dict[str, Any] = {}
    for link, items in groups.values():
        timeout = max((d.timeout if d is not None else None) or frames.request_timeout
                      for _n, _r, d in items)
        try:
            answers = link.read_slots([r for _n, r, _d in items], timeout=timeout)
        except ControllerFault as exc:   # the whole request failed: each read would have
            answers = [exc] * len(items)
        for (name, _r, demon), answer in zip(items, answers):
            out[name] = answer if isinstance(answer, ControllerFault) or demon is None \
                else answer.get(demon.result)
    return out


def ask_snapshot(frames: Any, monitor: str, tool_frame: str) -> Any:
    """Ask the link behind ``monitor``, if it can (``link.deviation_snapshot``), to have a stopped
    move's deviation carry the move's trace (GET_BEHAVIOR), the discrete sensors
    (:data:`SENSOR_SLOTS`, the gripper's of ``tool_frame``) and the controller's health: the
    link, or None."""
    link = getattr(frames.server(monitor), "link", None)
    if not hasattr(link, "deviation_snapshot"):
        return None
    slots = [[tool_frame if f == "$tool" else f, slot] for f, slot in SENSOR_SLOTS.values()]
    link.deviation_snapshot = {"slots": slots, "requests": [
        [monitor, "GET_BEHAVIOR", {}], [monitor, "CONSULT_SENSOR", {"sensor": "controller"}]]}
    return link


def from_snapshot(snap: Mapping[str, Any] | None, wanted: Mapping[str, tuple[str, str]]) -> dict[str, Any]:
    """The readings a deviation came with (``snap``, see :func:`ask_snapshot`): name -> value for
    the slots of ``wanted`` (name -> frame, slot) it holds, and ``controller`` (the health's
    answer), as :func:`read_together` gives them; empty without one."""
    if not snap:
        return {}
    values = {(f, s): v for f, s, v in snap["slots"]}
    out = {name: values[key] for name, key in wanted.items() if key in values}
    out["controller"] = snap["requests"][1]
    return out
