"""How values, answers and faults travel over OPC UA (both sides use this module).

Simple slot values travel as typed variants (Boolean, Int64, Double, String,
arrays of Int64 or Double); anything else (a list of error reports, a
mapping) as JSON text. Answers of methods are JSON text. Python floats
survive JSON exactly (``repr`` round-trips), so an answer read over OPC UA
equals the in-process one.

A controller fault travels as a Bad status code; the server also keeps the
fault's details in its diagnostics variable, which the client reads to raise
the same fault with the same message.

>>> to_variant([0.3, 0.0, 0.4, 0.0]).VariantType.name
'Double'
>>> from_plain(to_variant([{"source": "move"}]).Value, "plain")
[{'source': 'move'}]
>>> dumps({"x": np.float64(0.25), "ok": np.bool_(True)})
'{"x": 0.25, "ok": true}'
"""
from __future__ import annotations

import json
from typing import Any

import numpy as np
from asyncua import ua

from ..errors import ConnectionLost, ControllerFault, ControllerTimeout, SensorFault, UnknownServiceError

__all__ = ["dumps", "loads", "loads_mapping", "to_variant", "from_plain", "status_of", "fault_record", "raise_fault",
           "FAULT_STATUS"]


def _default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (set, frozenset, tuple)):
        return list(o)
    raise TypeError(f"cannot send a {type(o).__name__} over OPC UA")


def dumps(value: Any) -> str:
    return json.dumps(value, default=_default)


#: The longest JSON text read from the other side; the deepest nesting is
#: what Python's decoder allows before its recursion limit.
MAX_TEXT = 16 * 2**20


def loads(text: str, *, what: str = "answer") -> Any:
    """JSON text from the other side of the link, or None for no text.

    The other side may be any server (or client) on the endpoint: a text
    longer than :data:`MAX_TEXT`, nested past the decoder's limit or not JSON
    at all raises :class:`~cell.errors.ControllerFault` (``controller-fault``),
    never a Python error.
    """
    if not text:
        return None
    if len(text) > MAX_TEXT:
        raise ControllerFault(f"the {what} is {len(text)} characters long, more than {MAX_TEXT}")
    try:
        return json.loads(text)
    except RecursionError:
        raise ControllerFault(f"the {what} is JSON nested too deeply to read") from None
    except ValueError as exc:
        raise ControllerFault(f"the {what} is not JSON: {exc}") from None


def loads_mapping(text: str, *, what: str = "answer") -> dict | None:
    """:func:`loads` for a text that must hold a JSON object (or nothing)."""
    value = loads(text, what=what)
    if value is not None and not isinstance(value, dict):
        raise ControllerFault(f"the {what} is a JSON {type(value).__name__}, not an object")
    return value


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


def to_variant(value: Any) -> ua.Variant:
    """A slot value as a variant (see the module doc)."""
    value = _plain(value)
    if value is None:
        return ua.Variant(None, ua.VariantType.Null)
    if isinstance(value, bool):
        return ua.Variant(value, ua.VariantType.Boolean)
    if isinstance(value, int):
        return ua.Variant(value, ua.VariantType.Int64)
    if isinstance(value, float):
        return ua.Variant(value, ua.VariantType.Double)
    if isinstance(value, str):
        return ua.Variant(value, ua.VariantType.String)
    if isinstance(value, (list, tuple)) and value:
        items = [_plain(v) for v in value]
        if all(isinstance(v, int) and not isinstance(v, bool) for v in items):
            return ua.Variant(items, ua.VariantType.Int64)
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in items):
            return ua.Variant([float(v) for v in items], ua.VariantType.Double)
    return ua.Variant(dumps(value), ua.VariantType.String)


def from_plain(value: Any, encoding: str = "plain") -> Any:
    """A variant's Python value back as the slot value: JSON text (``encoding: json``, or text
    that opens with ``[`` or ``{``) is parsed."""
    if isinstance(value, str) and (encoding == "json" or value[:1] in ("[", "{")):
        if encoding == "json":
            return loads(value, what="slot value")
        try:
            return loads(value, what="slot value")
        except ControllerFault:
            pass  # plain text that opens with a bracket
    return value


#: Fault class -> status code, and back.
FAULT_STATUS = {
    "ControllerTimeout": ua.StatusCodes.BadTimeout,
    "ConnectionLost": ua.StatusCodes.BadNotConnected,
    "SensorFault": ua.StatusCodes.BadSensorFailure,
    "ControllerFault": ua.StatusCodes.BadDeviceFailure,
    "UnknownServiceError": ua.StatusCodes.BadMethodInvalid,
    "ValueError": ua.StatusCodes.BadInvalidArgument,
    "KeyError": ua.StatusCodes.BadInvalidArgument,
    "TypeError": ua.StatusCodes.BadInvalidArgument,
}
_CLASSES = {"ControllerTimeout": ControllerTimeout, "ConnectionLost": ConnectionLost, "SensorFault": SensorFault,
            "ControllerFault": ControllerFault}
_STATUS_DEFAULT = {ua.StatusCodes.BadTimeout: ControllerTimeout, ua.StatusCodes.BadNotConnected: ConnectionLost,
                   ua.StatusCodes.BadSensorFailure: SensorFault}


def status_of(exc: BaseException) -> int:
    for cls in type(exc).__mro__:
        if cls.__name__ in FAULT_STATUS:
            return FAULT_STATUS[cls.__name__]
    return ua.StatusCodes.BadInternalError


def fault_record(exc: BaseException, seq: int) -> dict:
    """What the diagnostics variable holds after ``exc``."""
    cls = next((c.__name__ for c in type(exc).__mro__ if c.__name__ in FAULT_STATUS), type(exc).__name__)
    message = str(exc.args[0]) if isinstance(exc, KeyError) and exc.args else str(exc)
    rec = {"seq": seq, "class": cls, "status": status_of(exc), "message": message}
    if isinstance(exc, ControllerFault):
        rec.update(fault=exc.fault, server=exc.server, service=exc.service)
    return rec


def raise_fault(status: int, record: dict | None, *, what: str, server: str | None, service: str | None) -> None:
    """Raise the fault a Bad ``status`` stands for (with the server's ``record`` when it matches)."""
    if record is not None and record.get("status") == status:
        cls = record.get("class")
        msg = record.get("message", "")
        if cls in _CLASSES:
            raise _CLASSES[cls](msg, fault=record.get("fault"), server=record.get("server"),
                                service=record.get("service"))
        if cls == "UnknownServiceError":
            raise UnknownServiceError(msg)
        if cls == "KeyError":
            raise KeyError(msg)
        if cls == "TypeError":
            raise TypeError(msg)
        if cls == "ValueError":
            raise ValueError(msg)
    name = ua.StatusCode(status).name
    cls = _STATUS_DEFAULT.get(status, ControllerFault)
    raise cls(f"{what} answered {name}", server=server, service=service)
