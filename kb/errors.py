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

__all__ = ["CellsupError", "Diagnostic", "InputError", "KBError", "UnsafeRuleError", "escape_controls",
           "escape_name"]

#: escaped besides the C0 and C1 controls: characters that show nothing or move text:
#: every Unicode format character (category Cf: bidi marks and isolates, zero-width space
#: and joiners, the BOM, tag characters, ...), line and paragraph separators, every space
#: but the plain one, variation selectors and the fillers that print as blanks. A name
#: holding one could look exactly like another (a rule named like a shipped one) or
#: reorder what follows it.
_BIDI = ("\u00a0\u00ad\u034f\u0600-\u0605\u061c\u06dd\u070f\u0890\u0891\u08e2\u115f\u1160"
         "\u1680\u17b4\u17b5\u180b-\u180f\u2000-\u200f\u2028-\u202f\u205f-\u206f\u2800\u3000"
         "\u3164\ufe00-\ufe0f\ufeff\uffa0\ufff9-\ufffb\U000110bd\U000110cd\U00013430-\U0001343f"
         "\U0001bca0-\U0001bca3\U0001d173-\U0001d17a\U000e0001-\U000e007f\U000e0100-\U000e01ef")
_CONTROL = re.compile(f"[\\x00-\\x08\\x0b-\\x1f\\x7f-\\x9f{_BIDI}]")
_NAME_CONTROL = re.compile(f"[\\x00-\\x1f\\x7f-\\x9f{_BIDI}]")


def _escape(match: re.Match) -> str:
    code = ord(match.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def escape_controls(text: str) -> str:
    r"""``text`` with its control characters (but line feeds and tabs), its
    bidirectional-text marks and its invisible characters written as ``\\xNN`` /
    ``\\uNNNN`` escapes, so that a file's name or text cannot drive or reorder
    the terminal, nor pass for another name.

    >>> escape_controls("red\x1b[2Jalert\u202e\n")
    'red\\x1b[2Jalert\\u202e\n'
    """
    return _CONTROL.sub(_escape, text)


def escape_name(name: str) -> str:
    r"""A file's name as shown: like :func:`escape_controls`, and line feeds and
    tabs escaped too, so that a name cannot print a line of its own.

    >>> escape_name("a\nkb check: OK\tz.clp")
    'a\\x0akb check: OK\\x09z.clp'
    """
    return _NAME_CONTROL.sub(_escape, name)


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
        path = escape_name(self.path)
        where = path if self.line is None else f"{path}:{self.line}"
        return f"{where}: [{self.code}] {escape_controls(self.message)}"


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
