"""Demons and methods: the dynamic link between frame slots and controllers.

A :class:`Demon` is attached to a slot facet (``if_read`` or ``if_write``); a
:class:`Method` is a slot whose value is an operation. Both name a *server*
(the controller's "mirror", paper §III-B-2 and Fig. 11) and a *service* of it;
firing them sends one request through :meth:`Server.request`. Nothing is
cached: every read of a slot with an ``if_read`` demon is a new request, which
is the paper's *dynamic persistence*.

Parameters may use ``$frame`` (the frame on whose behalf the demon fires) and,
for an ``if_write`` demon, ``$value`` (the value written); a write demon with
no ``$value`` sends the value as ``value=``.

>>> class Echo:
...     def request(self, service, *, timeout=None, **params):
...         return {"value": (service, params)}
>>> Demon("io", "READ_INPUT", {"sensor": "jig-present", "frame": "$frame"}).read(Echo(), "fixture_1")
('READ_INPUT', {'sensor': 'jig-present', 'frame': 'fixture_1'})
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Protocol

__all__ = ["Server", "Demon", "Method"]


class Server(Protocol):
    """What demons and methods need from a controller server."""

    def request(self, service: str, *, timeout: float | None = None, **params: Any) -> dict: ...


def _substitute(params: Mapping[str, Any], frame: str, value: Any = None) -> dict:
    out: dict[str, Any] = {}
    for key, v in params.items():
        if v == "$frame":
            out[key] = frame
        elif v == "$value":
            out[key] = value
        else:
            out[key] = v
    return out


@dataclass(frozen=True)
class Demon:
    """A request fired when a slot is read (``if_read``) or written (``if_write``).

    ``result`` is the key of the answer that holds the slot's value.
    """

    server: str
    service: str
    params: Mapping[str, Any] = field(default_factory=dict)
    result: str = "value"
    timeout: float | None = None

    def read_params(self, frame: str) -> dict:
        """The parameters a read on behalf of ``frame`` sends."""
        return _substitute(self.params, frame)

    def read(self, server: Server, frame: str, *, timeout: float | None = None) -> Any:
        answer = server.request(self.service, timeout=self.timeout or timeout, **self.read_params(frame))
        return answer.get(self.result)

    def write(self, server: Server, frame: str, value: Any, *, timeout: float | None = None) -> dict:
        params = _substitute(self.params, frame, value)
        if "$value" not in self.params.values():
            params["value"] = value
        return server.request(self.service, timeout=self.timeout or timeout, **params)


@dataclass(frozen=True)
class Method:
    """An operation of a controller (``move_wc``, ``hardhome`` ...).

    ``args`` names the positional arguments in order (``[x, y, z, q]``);
    ``params`` are fixed parameters sent with every call.
    """

    server: str
    service: str
    args: tuple[str, ...] = ()
    params: Mapping[str, Any] = field(default_factory=dict)
    timeout: float | None = None

    def bind_args(self, args: tuple, kwargs: Mapping[str, Any], frame: str) -> dict:
        if len(args) > len(self.args):
            raise TypeError(f"{self.service} takes {len(self.args)} positional arguments "
                            f"({', '.join(self.args) or 'none'}), got {len(args)}")
        params = _substitute(self.params, frame)
        params.update(zip(self.args, args))
        for key, v in kwargs.items():
            if key in params and key in self.args[: len(args)]:
                raise TypeError(f"{self.service} got two values for '{key}'")
            params[key] = v
        return params

    def call(self, server: Server, frame: str, args: tuple, kwargs: Mapping[str, Any], *,
             timeout: float | None = None) -> dict:
        kwargs = dict(kwargs)
        timeout = kwargs.pop("timeout", None) or self.timeout or timeout
        return server.request(self.service, timeout=timeout, **self.bind_args(args, kwargs, frame))
