"""pybullet, imported quietly: the one place :mod:`cell.sim` imports it from.

pybullet prints a build-time banner on C-level stderr when it loads and
connects; it means nothing to a user of the CLI, so :class:`QuietStderr`
silences the file descriptor meanwhile.
"""
from __future__ import annotations

import ctypes
import os
import sys

__all__ = ["p", "QuietStderr"]


class QuietStderr:
    """Silence C-level stderr while pybullet loads and connects."""

    def __enter__(self):
        self._fd = self._saved = None
        try:
            fd = sys.stderr.fileno()
        except (AttributeError, OSError, ValueError):
            return self
        sys.stderr.flush()
        self._fd, self._saved = fd, os.dup(fd)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, fd)
        os.close(devnull)
        return self

    def __exit__(self, *exc):
        if self._fd is None:
            return False
        try:
            ctypes.CDLL(None).fflush(None)
        except (OSError, AttributeError):
            pass
        os.dup2(self._saved, self._fd)
        os.close(self._saved)
        return False


def _import_pybullet():
    with QuietStderr():
        import pybullet
    return pybullet


p = _import_pybullet()
