"""Device actions that run in the simulated cell's one stepping loop (concurrent plan nodes).

A device of the cell other than the robot (a feeder's escapement, ...) runs an
action sample by sample, in the same loop that moves the robot: each time the
world advances one sensor sample (:meth:`cell.sim.scene.SimCell.advance_sample`),
every active device action advances one sample too. So two nodes of a plan's
concurrent stage, a robot motion and a feed, share simulated time: a physics step
moves every active device, and a stage takes as long as its longest branch.

An action is a generator: the code before its first ``yield`` runs when it is
started, each ``yield`` waits one sample, and its return value is the answer.
Actions advance in the order of their device names, so results never depend on
the order they were started in.
"""
from __future__ import annotations

from typing import Any, Callable, Generator

__all__ = ["DeviceActions"]

Action = Generator[None, None, dict]


class DeviceActions:
    """The device actions in progress in one simulated cell, advanced once per sample.

    Answers carry the sample index and the simulated time (s) the action started
    and finished at (``started_at``/``started_t``, ``finished_at``/``finished_t``).

    ``advance`` is what the cell calls after each sample's physics steps. A
    device has at most one action at a time; each action has a ticket (a number)
    under which its answer waits in :attr:`done` until :meth:`take` collects it.
    """

    def __init__(self, clock: Callable[[], int], seconds: Callable[[], float]) -> None:
        self._clock = clock          # the sample index
        self._seconds = seconds      # simulated seconds since the scene was reset
        self.active: dict[str, Action] = {}
        self.started_at: dict[str, int] = {}
        self.started_t: dict[str, float] = {}
        self.tickets: dict[str, int] = {}        # device -> ticket of its active action
        self.done: dict[int, dict] = {}
        self._next = 0

    def reset(self) -> None:
        """Forget every action (a scene reset): nothing keeps running."""
        self.active.clear()
        self.started_at.clear()
        self.started_t.clear()
        self.tickets.clear()
        self.done.clear()

    def busy(self, device: str) -> bool:
        return device in self.active

    def start(self, device: str, action: Action) -> dict:
        """Start ``action`` on ``device`` now (its code up to the first wait runs at once)."""
        if device in self.active:
            raise ValueError(f"{device} is busy with an action already")
        self._next += 1
        ticket = self.tickets[device] = self._next
        self.started_at[device] = self._clock()
        self.started_t[device] = round(self._seconds(), 4)
        self.active[device] = action
        times = {"started_at": self.started_at[device], "started_t": self.started_t[device]}
        self._step(device)
        return {"ticket": ticket, **times}

    def advance(self) -> None:
        """One sample went by: every active action advances one sample (device name order)."""
        for device in sorted(self.active):
            self._step(device)

    def _step(self, device: str) -> None:
        try:
            next(self.active[device])
        except StopIteration as stop:
            del self.active[device]
            answer: dict[str, Any] = dict(stop.value or {})
            answer.update(self._times(device))
            self.done[self.tickets.pop(device)] = answer

    def pause(self, device: str, ticket: int) -> dict | None:
        """Stop action ``ticket`` of ``device`` where it is (its effects not applied): its
        times, or None when it is not running (it finished: its answer stays in :attr:`done`)."""
        if self.tickets.get(device) != ticket:
            return None
        self.active.pop(device).close()
        del self.tickets[device]
        return self._times(device)

    def _times(self, device: str) -> dict:
        return {"started_at": self.started_at.pop(device), "started_t": self.started_t.pop(device),
                "finished_at": self._clock(), "finished_t": round(self._seconds(), 4)}

    def running(self, ticket: int) -> bool:
        return ticket in self.tickets.values()

    def take(self, ticket: int) -> dict | None:
        """The answer of finished action ``ticket`` (once), or None."""
        return self.done.pop(ticket, None)
