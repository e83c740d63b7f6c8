"""The request/response interface between frames and controller servers.

A server offers named services (``MOVE_WC``, ``CONSULT_SENSOR`` ...). Clients
call ``server.request(service, timeout=..., **params) -> dict``. This module's
:class:`RequestServer` is the in-process implementation: it dispatches to a
method ``svc_<service>`` (lower case), and it never lets a client wait longer
than the request's timeout. A server living in another process would offer
the same ``request`` over a socket; the frames would not change.

A *link* binds a cell's servers to the frames (:class:`Link`): the
:class:`InProcessLink` binds servers living in this process (the simulated
cell's, by default); :class:`cell.opcua.OpcuaLink` binds OPC UA servers through
a mapping in the cell model. The frames, and the supervisor above them, cannot
tell the two apart.

A simulated link fault (see :class:`LinkFaults`) makes requests fail the way a
real link does: no answer within the timeout (:class:`~cell.errors.ControllerTimeout`),
a late answer, or a dropped connection (:class:`~cell.errors.ConnectionLost`).

>>> class Echo(RequestServer):
...     name = "echo"
...     def svc_ping(self, text="hi"):
...         return {"value": text}
>>> s = Echo()
>>> s.request("PING", text="hello")
{'value': 'hello'}
>>> s.faults.not_answering = True
>>> s.request("PING", timeout=0.01)
Traceback (most recent call last):
...
cell.errors.ControllerTimeout: echo did not answer PING within 0.01 s
"""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Any, Mapping, Protocol

from .errors import ConnectionLost, ControllerTimeout, UnknownServiceError

__all__ = ["RequestServer", "LinkFaults", "Link", "InProcessLink"]

log = logging.getLogger(__name__)


@dataclass
class LinkFaults:
    """Link faults a test or the training module can switch on."""

    not_answering: bool = False
    delay_s: float = 0.0          # answer this late (a late answer past the timeout is a timeout)
    disconnected: bool = False

    def clear(self) -> None:
        self.not_answering, self.delay_s, self.disconnected = False, 0.0, False


class RequestServer:
    """Base of in-process servers: dispatch, timeout, link faults, a request log.

    ``requests`` counts the requests answered per service (demons are
    checked against it: each read of a device-backed slot is one request).
    """

    name = "server"
    default_timeout = 2.0
    enforce_elapsed = True   # an answer that took longer than the timeout is refused

    def __init__(self) -> None:
        self.faults = LinkFaults()
        self.requests: dict[str, int] = {}
        self.last_status = "ok"      # ok, timeout, late, disconnected: the `controller` signal

    def _wait(self, seconds: float) -> None:
        """How the client's wait for a late or missing answer passes: in real time here;
        a simulated controller (``cell.sim``) counts it in simulated time instead."""
        time.sleep(seconds)

    def services(self) -> list[str]:
        return sorted(n[4:].upper() for n in dir(self) if n.startswith("svc_"))

    def request(self, service: str, *, timeout: float | None = None, **params: Any) -> dict:
        """Run ``service`` with ``params``; raise instead of waiting past ``timeout`` seconds."""
        timeout = self.default_timeout if timeout is None else timeout
        handler = getattr(self, "svc_" + service.lower(), None)
        if handler is None:
            raise UnknownServiceError(f"{self.name} offers no service {service} "
                                      f"(it offers: {', '.join(self.services())})")
        if self.faults.disconnected:
            self.last_status = "disconnected"
            raise ConnectionLost(f"connection to {self.name} lost", server=self.name, service=service)
        if self.faults.not_answering or self.faults.delay_s > timeout:
            # emulate a controller that does not answer: the client waits its
            # timeout, not a moment longer, then gets the typed fault
            self._wait(timeout)
            self.last_status = "timeout"
            raise ControllerTimeout(f"{self.name} did not answer {service} within {timeout:g} s",
                                    server=self.name, service=service)
        start = time.monotonic()
        if self.faults.delay_s > 0:
            self._wait(self.faults.delay_s)
        answer = handler(**params)
        elapsed = time.monotonic() - start
        if self.enforce_elapsed and elapsed > timeout:
            # the answer came, but too late to be used: the client has given up
            self.last_status = "timeout"
            raise ControllerTimeout(f"{self.name} answered {service} after {elapsed:.3f} s "
                                    f"(timeout {timeout:g} s)", server=self.name, service=service)
        self.last_status = "late" if self.faults.delay_s > 0 else "ok"
        self.requests[service] = self.requests.get(service, 0) + 1
        return answer


class Link(Protocol):
    """How a cell's servers reach the frames: ``bind(frames)`` connects the servers the
    frames' demons and methods name; ``close()`` lets them go."""

    def bind(self, frames: Any) -> None: ...

    def close(self) -> None: ...


class InProcessLink:
    """Servers in this process, by the names the cell model gives them.

    >>> from cell.frames import FrameSystem
    >>> fs = FrameSystem()
    >>> InProcessLink({"echo": RequestServer()}).bind(fs)
    >>> sorted(fs.servers)
    ['echo']
    """

    def __init__(self, servers: Mapping[str, Any]) -> None:
        self.servers = dict(servers)

    def bind(self, frames: Any) -> None:
        for name, server in self.servers.items():
            frames.bind(name, server)

    def close(self) -> None:
        """In-process servers belong to their owner (the simulated cell closes them)."""
