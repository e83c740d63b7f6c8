r"""The ``cellsup kb shell`` prompt: a CLIPS read-eval loop over one :class:`~engine.clips.Engine`.

What is typed is checked like a rule file (unless ``--trust``), but for the
engine commands a person may type with plain atoms as arguments
(:data:`SHELL_COMMANDS`); ``(run)`` and ``(reset)`` go through the engine, so
firings are bounded and the KB facts come back after a reset, and are refused
(``KB315``) with any other argument than the engine takes, rather than handed
to CLIPS's own command, which has no budget. An expression typed has the
engine's time and memory budgets. Output and diagnostics have their control
characters escaped.

>>> import io
>>> from engine.clips import Engine
>>> out = io.StringIO()
>>> Shell(Engine(record=False), out=out).loop(io.StringIO("(+ 1 2) (str-cat a b)\n"))
>>> out.getvalue()
'3\n"ab"\n'
"""
from __future__ import annotations

import re
import sys

import clips

from kb.clp import open_parens, split_forms
from kb.errors import Diagnostic

from ..errors import CallbackError, ClipsError, EngineError
from .messages import escape_controls
from .values import format_value

__all__ = ["Shell", "SHELL_COMMANDS"]

# Engine commands the safety check refuses inside rules but a person at the
# prompt may type: with atoms only as arguments they cannot reach anything
# else, so the shell evaluates them directly.
SHELL_COMMANDS = (
    "run", "reset", "clear", "facts", "agenda", "rules", "watch", "unwatch", "matches",
    "refresh", "ppdefrule", "ppdeftemplate", "ppdeffacts", "ppdeffunction", "ppdefglobal",
    "list-defrules", "list-deftemplates", "list-deffacts", "list-deffunctions", "list-defglobals",
    "list-defmodules", "undefrule", "undeffacts", "undeftemplate", "undeffunction",
    "set-strategy", "get-strategy", "focus", "show-defglobals", "get-focus-stack", "exit",
)
_DIRECT_RE = re.compile(r"\(\s*(?:" + "|".join(re.escape(c) for c in SHELL_COMMANDS)
                        + r")(?:\s+[^\s()\"]+)*\s*\)")
_GLOBAL_RE = re.compile(r"\?\*[^\s()\"]+\*")
_INTEGER = re.compile(r"[+-]?\d{1,18}")
#: the commands the shell runs itself (or that end it), by what their arguments must be:
#: anything else would reach CLIPS's own command, outside the engine's budgets
_ARGUMENTS = {
    "run": lambda a: not a or (len(a) == 1 and bool(_INTEGER.fullmatch(a[0]))),
    "reset": lambda a: not a,
    "clear": lambda a: not a,
    "exit": lambda a: not a or (len(a) == 1 and bool(_INTEGER.fullmatch(a[0]))),
}
_SHAPES = {"run": "refused: (run) takes at most one integer, written as digits",
           "reset": "refused: (reset) takes no argument", "clear": "refused: (clear) takes no argument",
           "exit": "refused: (exit) takes at most one integer, written as digits"}


class Shell:
    """The ``kb shell`` loop over one engine; :meth:`execute` runs one input."""

    CONSTRUCTS = ("defrule", "deftemplate", "deffacts", "deffunction", "defglobal",
                  "defgeneric", "defmethod", "defmodule", "defclass", "definstances", "defmessage-handler")

    def __init__(self, engine, *, trust: bool = False, out=sys.stdout):
        self.engine = engine
        self.trust = trust
        self.out = out
        self.done = False
        self.errors = 0  # inputs refused or failed

    def execute(self, text: str, line: int = 1) -> None:
        """Run one form typed at the shell; ``line``: the input line it starts on
        (diagnostics name it). A refusal or an error counts in :attr:`errors`."""
        line += text[:len(text) - len(text.lstrip())].count("\n")
        stripped = text.strip()
        if not stripped:
            return
        direct = bool(_DIRECT_RE.fullmatch(stripped) or _GLOBAL_RE.fullmatch(stripped))
        if direct and re.fullmatch(r"\(\s*exit\s*([+-]?\d+\s*)?\)", stripped):
            self.done = True
            return
        if not self.trust and not direct:
            diags = self.engine.check_text(stripped, "<shell>")
            if diags:
                for d in diags:
                    at = d.line + line - 1 if d.line is not None else line
                    self.out.write(f"{Diagnostic(d.path, at, d.code, escape_controls(d.message))}\n")
                self.errors += 1
                return
        head = re.match(r"\(\s*([^\s()]+)", stripped)
        name = head.group(1) if head else ""
        args = stripped[1:-1].split()[1:] if direct else []
        if direct and name in _ARGUMENTS and not _ARGUMENTS[name](args):
            # CLIPS's own (run +1) or (reset x) would run outside the engine's budgets
            self.out.write(f"<shell>:{line}: [KB315] {escape_controls(stripped[:200])}: {_SHAPES[name]}\n")
            self.errors += 1
            return
        try:
            if direct and name == "run":
                n = self.engine.run(int(args[0]) if args else None)
                self._flush()
                self.out.write(f"{n} rules fired\n")
                return
            if direct and name == "reset":
                self.engine.reset()  # and the KB facts again, as a load would
                self._flush()
                return
            if name in self.CONSTRUCTS:
                self.engine.build(stripped, trust=True)
                self._flush()
                return
            value = self.engine.eval(stripped, raw=True)
            self._flush()
            if value is not None and not (isinstance(value, str) and str(value) == "" and name in ("facts", "agenda")):
                self.out.write(escape_controls(_clips_repr(value)) + "\n")
        except (ClipsError, CallbackError, EngineError) as exc:
            self._flush()
            self.errors += 1
            if isinstance(exc, ClipsError):
                for d in exc.diagnostics:
                    at = d.line + line - 1 if d.line is not None and d.path == "<build>" else (d.line or line)
                    path = "<shell>" if d.path == "<build>" else d.path
                    self.out.write(f"{Diagnostic(path, at, d.code, escape_controls(d.message))}\n")
            else:
                self.out.write(f"<shell>:{line}: {escape_controls(str(exc))}\n")
        except clips.CLIPSError as exc:
            self.errors += 1
            text_out = self.engine.take_output()
            self.out.write(escape_controls(text_out) if text_out.strip()
                           else f"<shell>:{line}: [ERROR] {escape_controls(str(exc))}\n")

    def _flush(self) -> None:
        text = escape_controls(self.engine.take_output())
        if text:
            self.out.write(text if text.endswith("\n") else text + "\n")

    def loop(self, stream) -> None:
        interactive = stream.isatty()
        self.engine.input = stream  # a rule's (read) takes the next input line
        buf = ""
        start = 1   # the input line buf starts on
        lines = 0   # input lines read so far
        while not self.done:
            if interactive:
                self.out.write("CLIPS> " if not buf else "  ... ")
                self.out.flush()
            line = stream.readline()
            if not line:
                if buf.strip():
                    self.execute(buf, start)
                break
            lines += 1
            if not buf:
                start = lines
            buf += line
            if open_parens(buf) > 0:
                continue
            # One line may hold several top-level forms.
            for at, form in split_forms(buf):
                self.execute(form, start + buf.count("\n", 0, at))
                if self.done:
                    break
            buf = ""
            self.out.flush()


def _clips_repr(value) -> str:
    if isinstance(value, (list, tuple)):
        return "(" + " ".join(_clips_repr(v) for v in value) + ")"
    if hasattr(value, "index") and hasattr(value, "template"):
        return f"<Fact-{value.index}>"
    if isinstance(value, str) and type(value) is str:
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return format_value(value)
