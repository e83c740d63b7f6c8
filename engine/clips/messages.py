r"""What CLIPS writes, read: its error messages turned into diagnostics, the
routers that catch its output (and feed its input), and control characters
made harmless.

>>> escape_controls("red\x1b[2Jalert\n")
'red\\x1b[2Jalert\n'
"""
from __future__ import annotations

import logging
import re
from collections import deque

import clips

from kb.errors import Diagnostic, escape_controls

from ..errors import CallbackError, RuleError
from . import _capi
from .values import to_python

__all__ = ["escape_controls", "clips_diagnostics", "halted_rule", "raise_run_errors", "wrap_callback", "Capture",
           "ErrorCapture",
           "Input", "fresh_env", "guard_format", "capture_of"]

clips_log = logging.getLogger("engine.clips")

def _undefined_template(echo: str) -> str | None:
    """``name`` where the echo ends in ``... (name (``, else None. The last
    token is read by hand: a search for that shape over the whole echo backtracks
    quadratically through a long run of ``(`` (a rule's comment can hold one)."""
    head = echo[:-2]
    if not echo.endswith(" (") or not head or head[-1].isspace():
        return None
    token = head.split()[-1]
    start = token.find("(")
    return token[start + 1:] if 0 <= start < len(token) - 1 else None


# CLIPS message ids -> our stable codes.
_CODE_OF = {
    "PRNTUTIL2": "KB301",   # syntax error
    "TMPLTDEF1": "KB303",   # invalid slot for the template
    "EXPRNPSR3": "KB304",   # missing function declaration
    "CSTRCPSR4": "KB305",   # cannot redefine while in use
    "CSTRNCHK1": "KB306",   # constraint violation (type / allowed values)
    "RULECSTR3": "KB306",
    "FACTRHS1": "KB302",    # template does not exist (RHS)
}

_MESSAGE_RE = re.compile(r"\[([A-Z]+\d+)\] (?:(.+?), Line (\d+): )?(.*)")


#: how much of CLIPS's error output one load or check reads (1 MiB)
MAX_MESSAGE_TEXT = 1 << 20


def clips_diagnostics(text: str, default_path: str = "<clips>") -> list[Diagnostic]:
    """Turn CLIPS error output into diagnostics ``path:line: [KB3xx] message``.

    >>> d = clips_diagnostics("[TMPLTDEF1] r.clp, Line 4: Invalid slot 'y' not defined.\\n")
    >>> str(d[0])
    "r.clp:4: [KB303] Invalid slot 'y' not defined. (CLIPS TMPLTDEF1)"
    """
    diags: list[Diagnostic] = []
    # CLIPS's own messages for a load are short; what is past this is what a
    # construct printed while it loaded, read no further (it could be huge)
    lines = text[:MAX_MESSAGE_TEXT].splitlines()
    for i, raw in enumerate(lines):
        m = _MESSAGE_RE.search(raw)
        if not m or not raw.lstrip().startswith("["):
            continue
        clips_id, path, line, message = m.groups()
        message = message.strip()
        # The rest of the message runs to the blank line; the echo follows "ERROR:".
        j = i + 1
        # (a line that starts a message of its own ends it: each line is read by one
        # message, so the scan stays linear however many lines there are)
        while j < len(lines) and lines[j].strip() and not lines[j].startswith("ERROR:") and \
                not lines[j].lstrip().startswith("["):
            message += " " + lines[j].strip()
            j += 1
        echo = []
        while j < len(lines) and not lines[j].strip():
            j += 1
        if j < len(lines) and lines[j].startswith("ERROR:"):
            k = j + 1
            while k < len(lines) and lines[k].strip() and not lines[k].lstrip().startswith("["):
                echo.append(lines[k].strip())
                k += 1
        code = _CODE_OF.get(clips_id, "KB300")
        if clips_id == "PRNTUTIL2" and echo:
            # CLIPS calls a pattern on a template it does not know a syntax error;
            # the echo ends at the offending "(name (" so the name can be given.
            name = _undefined_template(" ".join(echo))
            if name and not name.startswith(("defrule", "deftemplate", "deffacts")):
                code = "KB302"
                message = f"pattern on undefined template '{name}' ({message})"
        # the text may hold what a construct printed while it loaded: control
        # characters are shown escaped, never sent to the terminal
        diags.append(Diagnostic(path or default_path, int(line) if line else None, code,
                                escape_controls(f"{message} (CLIPS {clips_id})")))
    return diags


class Capture(clips.Router):
    """Router for one environment: output into a buffer and logging. (During a
    recorded run CLIPS writes into C buffers instead, handed here afterwards.)"""

    NAMES = frozenset({"stdout", "stdwrn"})

    #: the longest line of output kept, in characters (a longer one is cut, and says so)
    MAX_LINE = 4096
    #: the stderr text kept between two marks, in characters (the latest is kept)
    MAX_ERRORS = 1 << 20

    def __init__(self):
        # Above clipspy's error router (40); stderr is left to that router,
        # which passes it on to _ErrorCapture below it.
        super().__init__("cellsup-capture", 50)
        # the pieces of each name's unfinished line, joined only when it ends, so a
        # long line written a piece at a time costs its length, not its square
        self.partial: dict[str, list[str]] = {}
        self._pending: dict[str, list[int]] = {}   # name -> [characters kept, characters cut] of its line
        # at most 2000 lines of at most MAX_LINE characters: some 8 MiB, whatever the rules print
        self.lines: deque[str] = deque(maxlen=2000)
        self.errors: list[str] = []          # stderr text since the last mark
        self.quiet = False

    def query(self, name: str) -> bool:
        return name in self.NAMES

    def _error(self, message: str) -> None:
        errors = self.errors
        errors.append(message[-self.MAX_ERRORS:])
        if len(errors) % 256 == 0 or len(message) > self.MAX_LINE:
            text = "".join(errors)
            if len(text) > self.MAX_ERRORS:   # the latest is kept: CLIPS's own message comes last
                errors[:] = [text[-self.MAX_ERRORS:]]

    def _pend(self, name: str, piece: str) -> None:
        """``piece`` of ``name``'s unfinished line, kept up to :data:`MAX_LINE` characters."""
        kept = self._pending.setdefault(name, [0, 0])
        room = self.MAX_LINE - kept[0]
        if len(piece) > room:
            kept[1] += len(piece) - max(room, 0)
            piece = piece[:max(room, 0)]
        if piece:
            self.partial.setdefault(name, []).append(piece)
            kept[0] += len(piece)

    def _ended(self, name: str, last: str) -> str:
        """``name``'s unfinished line ended by ``last``, cut to :data:`MAX_LINE` (saying so)."""
        self._pend(name, last)
        kept = self._pending.pop(name, [0, 0])
        line = "".join(self.partial.pop(name, ()))
        return line + f" [... {kept[1]} more characters of this line cut]" if kept[1] else line

    def _whole(self, line: str) -> str:
        if len(line) <= self.MAX_LINE:
            return line
        return line[:self.MAX_LINE] + f" [... {len(line) - self.MAX_LINE} more characters of this line cut]"

    def write(self, name: str, message: str) -> None:
        if name == "stderr":
            self._error(message)
        if "\n" not in message:
            self._pend(name, message)
            return
        first, _, text = message.partition("\n")
        done = [self._ended(name, first)]
        # stderr text becomes an exception or a diagnostic; log it quietly.
        level = {"stdout": logging.INFO, "stdwrn": logging.WARNING}.get(name, logging.DEBUG)
        logged = not self.quiet and clips_log.isEnabledFor(level)
        keep = self.lines.maxlen
        if text.count("\n") > keep and not logged:
            # only the last lines are kept: the older ones are never made into
            # Python strings (a rule printing millions of lines cost ~50 bytes each)
            head, *more, rest = text.rsplit("\n", keep)
            done = [self._whole(head.rpartition("\n")[2])]
        else:
            *more, rest = text.split("\n")
        done.extend(self._whole(line) for line in more)
        if rest:
            self._pend(name, rest)
        for line in done:
            self.lines.append(line)
            if logged:
                clips_log.log(level, "%s", escape_controls(line))

    def take(self) -> str:
        text = "\n".join(self.lines)
        if self.lines:
            text += "\n"
        self.lines.clear()
        for name in list(self.partial):
            text += self._ended(name, "")   # (an unfinished line, its cut said too)
        self._pending.clear()
        return text


def halted_rule(text: str) -> str | None:
    """The rule CLIPS names in its "actions of defrule" error text, if any."""
    m = re.search(r"actions of defrule '?([^'\s]+?)'?\.?\s", text + " ")
    return m.group(1) if m else None

class Input(clips.Router):
    """The terminal's input (``stdin``) for ``read``/``readline`` in rules: the
    engine's :attr:`Engine.input` stream, at end of input when there is none,
    so that a rule never blocks on the process's own stdin."""

    def __init__(self, box: list):
        super().__init__("cellsup-input", 20)
        self.box = box            # [stream or None], shared with the engine across reloads
        self.back: list[int] = []

    def query(self, name: str) -> bool:
        return name == "stdin"

    def read(self, name: str) -> int:
        if self.back:
            return self.back.pop()
        stream = self.box[0]
        if stream is None:
            return -1
        ch = stream.read(1)
        if not ch:
            return -1
        data = ch.encode() if isinstance(ch, str) else ch
        if len(data) > 1:  # a multi-byte character: CLIPS reads bytes
            self.back.extend(reversed(data[1:]))
        return data[0]

    def unread(self, name: str, char: int) -> int:
        self.back.append(char)
        return 1


class ErrorCapture(clips.Router):
    """Receives stderr from clipspy's error router and hands it to :class:`Capture`."""

    def __init__(self, capture: Capture):
        super().__init__("cellsup-errors", 30)
        self.capture = capture

    def query(self, name: str) -> bool:
        return name == "stderr"

    def write(self, name: str, message: str) -> None:
        self.capture.write(name, message)



def fresh_env(input_box: list) -> clips.Environment:
    """A new environment with the engine's routers (output capture, stderr, input)."""
    env = clips.Environment()
    guard_format(env)
    cap = Capture()
    env.add_router(cap)
    env.add_router(ErrorCapture(cap))
    env.add_router(Input(input_box))
    return env


def guard_format(env: clips.Environment) -> None:
    """CLIPS's ``format`` in ``env`` checks a control string made at run time as
    the safety check does a literal one (see :func:`kb.clp.expressions.format_problem`)."""
    from kb.clp.expressions import format_problem

    _capi.guard_format(env._env, format_problem)


def capture_of(env: clips.Environment) -> Capture:
    """The output capture router of an environment :func:`fresh_env` made."""
    return next(r for r in env.routers() if isinstance(r, Capture))


def wrap_callback(name: str, fn, errors: list):
    """``fn`` as CLIPS function ``name`` calls it: arguments as plain Python; an
    exception it raises is noted in ``errors`` (``(name, exception)``), for
    :func:`raise_run_errors` to raise after the run (CLIPS cannot)."""
    def call(*args):
        try:
            return fn(*[to_python(a) for a in args])
        except Exception as exc:
            errors.append((name, exc))
            raise

    call.__name__ = name
    return call


def raise_run_errors(cap: Capture, callback_errors: list, env: clips.Environment,
                     rules_by_file: dict[str, list[str]] | None = None, running=None) -> None:
    """After a run: CallbackError for the first Python exception a rule's call
    raised (``callback_errors``: ``(function, exception)`` pairs), RuleError
    for a CLIPS run-time error, naming the rule whose actions CLIPS stopped
    (``running``, a :class:`~engine.clips.blame.Running`; without it, the
    rule CLIPS's text names, which a rule's output can imitate) and its file
    (``rules_by_file``); the error state is cleared. Only an error CLIPS itself
    stopped the run on counts (its halt flag is set): text a rule printed to
    ``stderr`` that looks like one is output."""
    if callback_errors:
        name, exc = callback_errors[0]
        callback_errors.clear()
        env.clear_error_state()
        rule = running.stopped if running is not None else halted_rule("".join(cap.errors))
        cap.errors.clear()
        where = f" in the actions of rule '{rule}'" if rule else ""
        raise CallbackError(f"Python function '{name}'{where} raised "
                            f"{type(exc).__name__}: {exc}", function=name, rule=rule) from exc
    text = "".join(cap.errors)
    cap.errors.clear()
    stopped = _capi.halt_execution(_capi.addr(env._env))
    if stopped:
        _capi.set_halt_execution(_capi.addr(env._env), False)
    if stopped and re.search(r"\[[A-Z]+\d+\]", text):
        msg = " ".join(line.strip() for line in text.strip().splitlines() if line.strip())
        # CLIPS names the rule last, after the error it stopped on (a rule's own
        # printout to stderr comes before it)
        named = re.findall(r"actions of defrule '?([^'\s]+?)'?\.?\s", text + " ")
        rule = running.stopped if running is not None else named[-1] if named else None
        file = next((f for f, names in (rules_by_file or {}).items() if rule in names), None)
        raise RuleError(f"CLIPS run-time error: {msg}", rule=rule, file=file)
