"""The project's error hierarchy.

Every error a user can cause derives from :class:`InputError` and prints as
``path:line: [CODE] message``; the CLI prints it (never a traceback) and exits 1.
Faults of the cell or the engine at run time derive from :class:`CellsupError`
directly. ``kb`` sits at the bottom of the import graph, so the root lives here
and the other packages subclass it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable

__all__ = ["CellsupError", "Diagnostic", "InputError", "KBError", "UnsafeRuleError", "escape_controls"]

_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def escape_controls(text: str) -> str:
    r"""``text`` with its control characters (but line feeds and tabs) written as
    ``\\xNN`` escapes, so that a file's name or text cannot drive the terminal.

    >>> escape_controls("red\x1b[2Jalert\n")
    'red\\x1b[2Jalert\n'
    """
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", text)


class CellsupError(Exception):
    """Root of every error cellsup raises on purpose."""


@dataclass(frozen=True, order=True)
class Diagnostic:
    """One problem in one input file.

    >>> str(Diagnostic("kb/taxonomy.yaml", 12, "KB102", "unknown parent 'colision'"))
    "kb/taxonomy.yaml:12: [KB102] unknown parent 'colision'"
    """

    path: str
    line: int | None
    code: str
    message: str

    def __str__(self) -> str:
        # a file's name or text may hold terminal escapes: shown escaped
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        return escape_controls(f"{where}: [{self.code}] {self.message}")


class InputError(CellsupError):
    """A problem in something the user gave us; holds one or more diagnostics.

    >>> e = InputError("bad value", path="p.yaml", line=3, code="KB100")
    >>> str(e)
    'p.yaml:3: [KB100] bad value'
    >>> e.diagnostics[0].line
    3
    """

    def __init__(
        self,
        message: str = "",
        *,
        path: str | None = None,
        line: int | None = None,
        code: str = "E000",
        diagnostics: Iterable[Diagnostic] | None = None,
    ) -> None:
        diags = list(diagnostics or [])
        if not diags:
            diags = [Diagnostic(str(path) if path is not None else "<input>", line, code, message)]
        self.diagnostics: list[Diagnostic] = diags
        super().__init__("\n".join(str(d) for d in diags))

    @property
    def path(self) -> str:
        return self.diagnostics[0].path

    @property
    def line(self) -> int | None:
        return self.diagnostics[0].line

    @property
    def code(self) -> str:
        return self.diagnostics[0].code


class KBError(InputError):
    """A knowledge-base file (YAML or .clp) is malformed or inconsistent."""


class UnsafeRuleError(KBError):
    """A .clp file calls a function outside the safe allowlist."""
