"""Errors of the cell package.

Two kinds, kept apart on purpose:

- :class:`CellModelError` (an :class:`~kb.errors.InputError`): a cell model
  YAML file is wrong; printed as ``path:line: [CM1xx] message``.
- :class:`ControllerFault` and its subclasses: the cell misbehaved at run time
  (a controller that does not answer, a dropped link, a sensor gone bad). Each
  carries ``.fault``, the name of the system-fault node of the error taxonomy it
  maps to, so the supervisor can diagnose it instead of crashing.

CellModelError codes (stable; tests assert them). ``CM100``-``CM105`` are the
shared meanings of :mod:`kb.yamlio` (syntax, wrong type, missing key, unknown
key, duplicate key, value not allowed); the cell's own:

====== ==================================================================
CM110  ``is_a`` names a frame that does not exist
CM111  ``is_a`` cycle
CM112  a relation slot names a frame that does not exist
CM113  a frame is defined twice (in one or several files)
CM114  malformed ``inherits`` (expected ``inclusion(slot, ...)``)
CM115  inverse relations disagree (``a`` says its inverse is ``b``, ``b`` says another)
CM116  a slot mixes facets and plain keys
CM117  a demon or method names a server that is not declared
CM118  a frame uses a name reserved for the frame system
====== ==================================================================

>>> str(CellModelError("unknown frame 'robt'", path="kb/cell/blearn.yaml", line=7, code="CM110"))
"kb/cell/blearn.yaml:7: [CM110] unknown frame 'robt'"
>>> e = ControllerTimeout("operational_server did not answer MOVE_WC in 0.1 s")
>>> e.fault
'controller-not-answering'
"""
from __future__ import annotations

from kb.errors import CellsupError, InputError

__all__ = [
    "CellModelError",
    "FrameLookupError",
    "ControllerFault",
    "ControllerTimeout",
    "ConnectionLost",
    "SensorFault",
    "SlotError",
    "UnknownServiceError",
]


class CellModelError(InputError):
    """A cell model file is malformed or inconsistent (codes CM1xx)."""


class FrameLookupError(CellsupError, KeyError):
    """No such frame, slot or method (a ``KeyError``, so ``except KeyError`` works)."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


class SlotError(CellsupError, TypeError):
    """A slot was used the wrong way (writing a read-only device slot, calling a value)."""


class UnknownServiceError(CellsupError, LookupError):
    """A server was asked for a service it does not offer."""


class ControllerFault(CellsupError):
    """A controller or sensor failed at run time.

    ``fault`` is the taxonomy node name (kebab-case) the supervisor diagnoses;
    ``server`` and ``service`` say where it happened when known.
    """

    default_fault = "controller-fault"

    def __init__(self, message: str = "", *, fault: str | None = None,
                 server: str | None = None, service: str | None = None) -> None:
        super().__init__(message)
        self.fault = fault or self.default_fault
        self.server = server
        self.service = service


class ControllerTimeout(ControllerFault):
    """The controller did not answer within the request's timeout."""

    default_fault = "controller-not-answering"


class ConnectionLost(ControllerFault):
    """The link to the controller's server is gone (or was never bound)."""

    default_fault = "connection-lost"


class SensorFault(ControllerFault):
    """A sensor gives no usable reading (dropout, frozen, saturated, NaN, stuck)."""

    default_fault = "ft-dropout"
