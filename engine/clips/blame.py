"""Which rule CLIPS was running, from CLIPS itself.

A fault of a run is charged to the file of the rule whose actions were
running. That rule is taken from CLIPS's own before-and-after-firing
callbacks, never from text: what rules print (to ``stderr`` or ``t``) can look
exactly like CLIPS's "actions of defrule" messages, and a rule in a module of
its own may carry the name of a rule of another file. A rule is named
module-qualified (``ZZ::name``) unless it is in ``MAIN``, as the engine's
``rules_by_file`` names it; CLIPS fires only the activations of the module
whose agenda is at the top of the focus stack, so that module is the rule's.
"""
from __future__ import annotations

import ctypes

from . import _capi
from ._capi import ffi, lib

__all__ = ["qualified", "firing_rule", "Running", "next_rule"]


def _c_function(c_name: str, kind: str):
    """CLIPS's C function ``c_name`` (which clipspy's cffi layer does not
    declare), callable through cffi as type ``kind``."""
    return ffi.cast(kind, ctypes.cast(getattr(_capi._SO, c_name), ctypes.c_void_p).value)


_error = _c_function("GetEvaluationError", "bool(*)(Environment *)")
_halted = _c_function("GetHaltExecution", "bool(*)(Environment *)")


def qualified(module: str, name: str) -> str:
    """A rule's name as the engine gives it: bare in ``MAIN``, else ``MODULE::name``.

    >>> qualified("MAIN", "r"), qualified("ZZ", "r")
    ('r', 'ZZ::r')
    """
    return name if module == "MAIN" else f"{module}::{name}"


def firing_rule(env_ptr, act) -> str:
    """The qualified name of the rule of activation ``act``, about to fire
    (from the focus module's agenda)."""
    focus = lib.GetFocus(env_ptr)
    module = ffi.string(lib.DefmoduleName(focus)).decode() if focus != ffi.NULL else "MAIN"
    return qualified(module, ffi.string(lib.ActivationRuleName(act)).decode())


class Running:
    """The rule whose actions CLIPS runs in an environment, kept by CLIPS's
    firing callbacks (a few microseconds a firing)."""

    __slots__ = ("last", "stopped", "_env", "_hooks")

    def __init__(self, env):
        self.last: str | None = None     # the rule that began firing last since :meth:`clear`
        self.stopped: str | None = None  # the rule whose actions CLIPS halted (an error, a budget)
        self._env = env._env

        @ffi.callback(_capi.RULE_FIRES)
        def before(env_ptr, act, context) -> None:
            self.last = firing_rule(env_ptr, act)

        @ffi.callback(_capi.RULE_FIRES)
        def after(env_ptr, act, context) -> None:
            # CLIPS calls this after halted actions too: its halt flag tells them
            if self.stopped is None and _halted(env_ptr):
                self.stopped = self.last

        self._hooks = (before, after)   # kept alive for as long as they are added
        _capi.add_hook(self._env, "BeforeRuleFires", b"cellsup-blame-before", before)
        _capi.add_hook(self._env, "AfterRuleFires", b"cellsup-blame-after", after)

    def clear(self) -> None:
        """Forget the firings so far (a new run starts)."""
        self.last = self.stopped = None


def next_rule(env_ptr) -> str | None:
    """The rule of the first activation on the current module's agenda (the
    one about to fire when a run stopped between two firings), qualified."""
    nxt = lib.GetNextActivation(env_ptr, ffi.NULL)
    if nxt == ffi.NULL:
        return None
    module = lib.GetCurrentModule(env_ptr)
    return qualified(ffi.string(lib.DefmoduleName(module)).decode() if module != ffi.NULL else "MAIN",
                     ffi.string(lib.ActivationRuleName(nxt)).decode())
