"""Errors raised by the engine package.

Load problems in ``.clp`` files are the user's input (:class:`ClipsError`, codes
KB3xx, with the file and line CLIPS reports). A Python exception inside a CLIPS
callback is a programming fault, re-raised after ``run`` as
:class:`CallbackError` with the original exception as ``__cause__``.

Codes:

========  ==========================================================
KB300     CLIPS refused a construct (other reasons)
KB301     .clp syntax error
KB302     pattern on an undefined template
KB303     slot not defined in the template
KB304     call of an undefined function
KB305     construct redefined while in use
KB306     a value violates a slot constraint (type, allowed values)
KB307     a .clp file cannot be read, or is refused unread (a FIFO, a device, a link out of its folder)
KB310     loading a .clp file (tried first in a separate process) crashed CLIPS or ran past its
          time or memory budget
PL1xx     plan files (see the supervisor's plan loader)
EX1xx     explanation queries (unknown failure, bad evidence)
========  ==========================================================
"""
from __future__ import annotations

from kb.errors import CellsupError, InputError

__all__ = ["EngineError", "ClipsError", "CallbackError", "BudgetError", "RuleError", "PlanError", "ExplainError"]


class EngineError(CellsupError):
    """The CLIPS engine was used wrongly or failed at run time.

    >>> isinstance(EngineError("no KB loaded"), CellsupError)
    True
    """


class ClipsError(InputError):
    """CLIPS refused a ``.clp`` file; holds one diagnostic per CLIPS message.

    >>> str(ClipsError("Invalid slot 'y'", path="r.clp", line=4, code="KB303"))
    "r.clp:4: [KB303] Invalid slot 'y'"
    """


class CallbackError(EngineError):
    """A Python function called from a CLIPS rule raised.

    ``rule`` names the rule whose action called it, when known; the original
    exception is ``__cause__``.
    """

    def __init__(self, message: str, *, function: str | None = None, rule: str | None = None):
        super().__init__(message)
        self.function = function
        self.rule = rule


class BudgetError(EngineError):
    """A run of the rules went past its budget of rule firings and was stopped.

    A fault of the knowledge base: ``rule`` names the rule that was about to fire
    again, ``file`` the ``.clp`` file that defines it (None when typed in).
    """

    def __init__(self, message: str, *, rule: str | None = None, file: str | None = None):
        super().__init__(message)
        self.rule = rule
        self.file = file


class RuleError(EngineError):
    """CLIPS stopped a run on an error in a rule's actions (an argument of the
    wrong type, an index out of range...): a fault of the knowledge base.
    ``rule`` names the rule CLIPS named, ``file`` the ``.clp`` file that
    defines it (None when typed in or unknown)."""

    def __init__(self, message: str, *, rule: str | None = None, file: str | None = None):
        super().__init__(message)
        self.rule = rule
        self.file = file


class PlanError(InputError):
    """A plan file is malformed (codes PL1xx)."""


class ExplainError(InputError):
    """An explanation query names something the causal graph does not know (EX1xx)."""
