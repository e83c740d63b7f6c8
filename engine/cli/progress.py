"""Progress on stderr for work that takes more than a couple of seconds.

On a terminal a :class:`Progress` redraws one bar line with ``\\r``; when
stderr is a file or a pipe it prints plain lines instead, at most one every
``PLAIN_EVERY_S`` seconds (``plain_every_s``; 0: one per step), and always the
last one, so a log stays readable.
:func:`say` prints one line for a phase of a longer job (the demo's steps).

Progress is off with ``cellsup --quiet`` (:func:`configure`) or the
environment variable ``CELLSUP_PROGRESS=off``; the results on stdout are
the same either way.

>>> import io
>>> out = io.StringIO()
>>> with Progress(3, "episodes", stream=out) as bar:
...     for i in range(3):
...         bar.update(note=f"{i + 1} failures provoked")
>>> out.getvalue().splitlines()[-1].split(",")[0]
'episodes: 3/3 (100%)'
"""
from __future__ import annotations

import os
import sys
import time
from typing import TextIO

__all__ = ["Progress", "configure", "enabled", "say"]

ENV = "CELLSUP_PROGRESS"
PLAIN_EVERY_S = 2.0
REDRAW_EVERY_S = 0.1
WIDTH = 30

_configured: bool | None = None
_t0 = time.perf_counter()


def configure(on: bool | None) -> None:
    """Turn progress on or off for this process (None: from the environment)."""
    global _configured, _t0
    _configured = on
    _t0 = time.perf_counter()


def enabled() -> bool:
    if _configured is not None:
        return _configured
    return os.environ.get(ENV, "on").strip().lower() not in ("off", "0", "no", "false")


def say(text: str, stream: TextIO | None = None) -> None:
    """One progress line (a phase of a longer job), with the time since start."""
    if not enabled():
        return
    stream = stream or sys.stderr
    stream.write(f"[{time.perf_counter() - _t0:6.1f}s] {text}\n")
    stream.flush()


class Progress:
    """A bar for ``total`` steps of ``what`` (``episodes``, ``folds``, ``runs``)."""

    def __init__(self, total: int, what: str, *, stream: TextIO | None = None, tty: bool | None = None,
                 plain_every_s: float | None = None):
        self.total = max(int(total), 1)
        self.plain_every_s = PLAIN_EVERY_S if plain_every_s is None else float(plain_every_s)
        self.what = what
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty() if tty is None else tty
        self.on = enabled()
        self.done = 0
        self.note = ""
        self.start = time.perf_counter()
        # a plain log gets its first line only when the work is not over in a moment
        self._last = float("-inf") if self.tty or not self.plain_every_s else self.start
        self._drawn = False

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def update(self, step: int = 1, note: str = "") -> None:
        self.done = min(self.done + step, self.total)
        self.note = note or self.note
        now = time.perf_counter()
        final = self.done >= self.total
        every = REDRAW_EVERY_S if self.tty else self.plain_every_s
        if self.on and (final or now - self._last >= every):
            self._draw(now)

    def _line(self, now: float) -> str:
        rate = self.done / max(now - self.start, 1e-9)
        note = f", {self.note}" if self.note else ""
        if self.tty:
            fill = int(WIDTH * self.done / self.total)
            return f"[{'#' * fill}{'.' * (WIDTH - fill)}] {self.done}/{self.total} {self.what}{note}, {rate:.1f}/s"
        return f"{self.what}: {self.done}/{self.total} ({100 * self.done // self.total}%){note}, {rate:.1f}/s"

    def _draw(self, now: float) -> None:
        self._last = now
        if self.tty:
            self.stream.write("\r" + self._line(now) + ("\n" if self.done >= self.total else ""))
        else:
            self.stream.write(self._line(now) + "\n")
        self._drawn = self.done < self.total
        self.stream.flush()

    def close(self) -> None:
        """End the bar line if it was left open (work stopped before the total)."""
        if self.on and self.tty and self._drawn:
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False
