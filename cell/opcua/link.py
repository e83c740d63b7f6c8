"""The OPC UA link: the cell's frames bound to OPC UA servers through a mapping.

:class:`OpcuaLink` is a :class:`~cell.opcua.session.Session` to an endpoint
(connecting, reconnecting and the faults of the link are there), and
:meth:`OpcuaLink.bind` rebinds the frame system: each slot the mapping names
gets demons and methods that read, write or call its OPC UA node, and each
controller server the frames name (``operational_server``,
``low_level_monitor``) is bound to a proxy that calls the mapped method of
each service. The supervisor keeps reading slots and calling methods; it
cannot tell this link from the in-process one.

Faults come out as the cell's named system faults, never as a motion
failure: an answer that does not come within the timeout is
:class:`~cell.errors.ControllerTimeout` (``controller-not-answering``); a
dropped connection, a closed session or a dropped subscription is
:class:`~cell.errors.ConnectionLost` (``connection-lost``). The next request
reconnects, with exponential backoff.

A deviation the low-level monitor finds beside the controller reaches the
link as a subscribed change of the monitor's ``deviation`` variable. A move
that was stopped is answered once that notification has arrived: from the
notification itself when it names the call and comes first (it carries the
call's answer), the call's own answer then joined by the link's next use;
else from the call's answer with the notification's deviation.

>>> from cell.opcua import Credentials
>>> link = OpcuaLink("opc.tcp://127.0.0.1:4840/cellsup", credentials=Credentials(insecure=True))
>>> link.endpoint, link.connected
('opc.tcp://127.0.0.1:4840/cellsup', False)
"""
from __future__ import annotations

import asyncio
import logging
import secrets
from dataclasses import replace
from typing import Any

from asyncua import Client, ua

from ..demons import Demon, Method
from ..errors import ConnectionLost, ControllerFault, UnknownServiceError
from . import codec
from .mapping import check_against_model
from .session import SESSION_GONE, EarlyNote, Session, node_id

__all__ = ["OpcuaLink", "ServerProxy"]

log = logging.getLogger(__name__)

SLOT_READ, SLOT_WRITE, SLOT_CALL = "@READ", "@WRITE", "@CALL"
# what a request raises when the link itself failed (exchange() names the fault)
_LINK_FAILURES = (ua.UaStatusCodeError, OSError, ConnectionError, asyncio.CancelledError, asyncio.TimeoutError,
                  RuntimeError)


class ServerProxy:
    """What the frames see of one controller server behind the link (``request``)."""

    def __init__(self, link: "OpcuaLink", name: str) -> None:
        self.link = link
        self.name = name

    @property
    def last_status(self) -> str:
        return self.link.last_status

    def request(self, service: str, *, timeout: float | None = None, **params: Any) -> dict:
        return self.link.request(self.name, service, timeout=timeout, **params)


class OpcuaLink(Session):
    """A link to a cell's OPC UA server(s) (see the module doc).

    ``mapping``: a :class:`~cell.opcua.mapping.Mapping` or the name of one in the cell model
    (default ``blearn-sim``); ``pki``: the folder of this client's certificate (made on first
    use). Timeouts are in seconds: ``read_timeout`` for reads, writes and services,
    ``call_timeout`` for frame methods (a move runs while the call waits).
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        #: What a stopped move's deviation notification should carry, taken by the server at
        #: detection time (``{"slots": [[frame, slot] ...], "requests": [[server, service,
        #: params] ...]}``; set by the supervisor's port before a move; None: nothing).
        self.deviation_snapshot: dict | None = None
        self._deferred: list[tuple[str, list[tuple[str, dict]]]] = []
        # the names this link gives its calls in the server's deviation notifications (unique
        # among the clients of one server, whose notifications every subscriber sees)
        self._call_prefix, self._calls = secrets.token_hex(6), 0

    def defer(self, server: str, requests: list[tuple[str, dict]]) -> None:
        """Send ``requests`` of ``server`` (as :meth:`request_many`) in one exchange right before
        the link's next exchange, whatever it is, instead of now: the server still runs them
        before anything asked after them. A fault of one is logged (as a reset sent alone
        whose fault nobody waited for); a fault of the link meets that next exchange."""
        if requests:
            self._deferred.append((server, list(requests)))

    def exchange(self, server: str, service: str, what: str, limit: float, make, *, first: str | None = None) -> Any:
        self._send_deferred()
        return super().exchange(server, service, what, limit, make, first=first)

    def _send_deferred(self) -> None:
        while self._deferred:
            server, requests = self._deferred.pop(0)
            what = f"{server} " + ", ".join(service for service, _p in requests)
            answers = super().exchange(server, requests[0][0], what, self.read_timeout,
                                       lambda: self._request_many(server, requests, None))
            for (service, _p), answer in zip(requests, answers):
                if isinstance(answer, Exception):
                    log.info("%s %s (sent after the move) failed: %s", server, service, answer)

    def request(self, server: str, service: str, *, timeout: float | None = None, **params: Any) -> dict:
        """One request of ``server``'s ``service`` (or a slot operation, see :meth:`bind`)."""
        if service in (SLOT_READ, SLOT_WRITE):
            limit = max(self.read_timeout, timeout or 0.0)
        else:
            limit = self.call_timeout if service == SLOT_CALL else max(self.read_timeout, timeout or 0.0)
        what = params.get("_slot") or f"{server}.{service}"
        first = None
        if service == SLOT_CALL and self.deviation_snapshot and self.mapping.deviation:
            # the server names this call in the deviation notification of a move it stops: the
            # supervisor goes on from the notification, the call's own answer is joined later
            self._calls += 1
            first = params["_first"] = f"{self._call_prefix}-{self._calls}"
        answer = self.exchange(server, service, what, limit, lambda: self._request(server, service, timeout, params),
                               first=first)
        if isinstance(answer, EarlyNote):
            return self._from_note(answer)
        if isinstance(answer, dict) and "deviation_seq" in answer:
            answer = self._with_deviation(server, service, answer)
        return answer

    def _from_note(self, note: EarlyNote) -> dict:
        """A stopped move's answer as its deviation notification carries it (the same as the
        call's own answer with the notification's deviation and snapshot)."""
        answer = dict(note["answer"])
        answer.pop("deviation_seq", None)
        answer["deviation"] = note["deviation"]
        if note.get("snapshot") is not None:
            answer["snapshot"] = note["snapshot"]
        self.last_deviation = dict(note)
        return answer

    def read_slots(self, reads: list[tuple[str, str, dict]], *, timeout: float | None = None) -> list:
        """Many slot reads in one OPC UA Read request: ``reads`` are the ``(server, service,
        params)`` the slots' if-read demons would send one at a time. Returns, in order, each
        read's answer (``{"value": ...}``) or the :class:`~cell.errors.ControllerFault` that read
        alone would have raised (a sensor's bad status). A fault of the whole request (no answer
        within the timeout, a dropped connection) is raised, as one read's would be. Requests
        that are not variable reads (a service call) are sent in order right behind the Read,
        without waiting for its answer."""
        if not reads:
            return []
        server = reads[0][0]
        what = f"{len(reads)} slots"
        limit = max(self.read_timeout, timeout or 0.0)
        return self.exchange(server, SLOT_READ, what, limit, lambda: self._read_many(reads, timeout))

    def request_many(self, server: str, requests: list[tuple[str, dict]], *, timeout: float | None = None) -> list:
        """Many requests of ``server`` (``(service, params)``, no slot operations) in one exchange:
        all are sent at once, in order, and the server answers them in that order, so the link
        waits one round trip instead of one per request. Returns, in order, each answer or the
        exception that request alone would have raised (a :class:`~cell.errors.ControllerFault`,
        the server's refusal); a fault of the whole exchange (no answer within the timeout, a
        dropped connection) is raised."""
        if not requests:
            return []
        what = f"{server} " + ", ".join(service for service, _p in requests)
        limit = max(self.read_timeout, timeout or 0.0)
        answers = self.exchange(server, requests[0][0], what, limit,
                                lambda: self._request_many(server, requests, timeout))
        return [self._with_deviation(server, service, a) if isinstance(a, dict) and "deviation_seq" in a else a
                for (service, _p), a in zip(requests, answers)]

    async def _request_many(self, server: str, requests: list[tuple[str, dict]], timeout: float | None) -> list:
        async def one(service: str, params: dict) -> Any:
            try:
                return await self._request(server, service, timeout, dict(params))
            except _LINK_FAILURES:
                raise   # the whole exchange's fault, named by exchange()
            except Exception as exc:  # noqa: BLE001 - what this request alone would raise, in its place
                return exc
        # each task writes its request before its first wait: they go out in this order
        tasks = [asyncio.ensure_future(one(service, params)) for service, params in requests]
        try:
            return list(await asyncio.gather(*tasks))
        except BaseException:
            for t in tasks:
                t.cancel()
            raise

    async def _read_many(self, reads: list[tuple[str, str, dict]], timeout: float | None) -> list:
        client = self.client
        if client is None:
            raise ConnectionResetError("not connected")
        batch = [i for i, (_s, service, _p) in enumerate(reads) if service == SLOT_READ]
        keys = {i: tuple(reads[i][2]["_slot"].split(".", 1)) for i in batch}
        out: list = [None] * len(reads)

        async def others() -> None:
            # the other requests, one after the other, sent behind the Read without waiting for it
            for i, (server, service, params) in enumerate(reads):
                if i not in keys:
                    try:
                        out[i] = await self._request(server, service, timeout, dict(params))
                    except ControllerFault as exc:
                        out[i] = exc
        read = asyncio.ensure_future(client.read_attributes(
            [client.get_node(self._nodes[self.mapping.slots[keys[i]].read]) for i in batch])) if batch else None
        await asyncio.sleep(0)   # the Read goes out first
        rest = asyncio.ensure_future(others())
        try:
            values = await read if read is not None else []
        except BaseException:
            rest.cancel()
            raise
        await rest
        for i, dv in zip(batch, values):
            server, service, _params = reads[i]
            entry = self.mapping.slots[keys[i]]
            if dv.StatusCode is not None and dv.StatusCode.is_bad():
                try:
                    await self._bad(client, dv.StatusCode.value, f"{keys[i][0]}.{keys[i][1]}", server, service)
                except ControllerFault as exc:
                    out[i] = exc
                continue
            out[i] = {"value": codec.from_plain(dv.Value.Value if dv.Value is not None else None, entry.encoding)}
        return out

    def _with_deviation(self, server: str, service: str, answer: dict) -> dict:
        seq = answer.pop("deviation_seq")
        note = self._deviations.wait(int(seq), self.deviation_timeout)
        if note is None:
            self.last_status = "disconnected"
            self._lost()
            raise ConnectionLost(f"the low-level monitor's deviation {seq} did not reach the supervisor within "
                                 f"{self.deviation_timeout:g} s (subscription lost)", server=server, service=service)
        answer["deviation"] = note["deviation"]
        if note.get("snapshot") is not None:
            answer["snapshot"] = note["snapshot"]
        self.last_deviation = note
        return answer

    async def _request(self, server: str, service: str, timeout: float | None, params: dict) -> dict:
        client = self.client
        if client is None:
            raise ConnectionResetError("not connected")
        m = self.mapping
        if service in (SLOT_READ, SLOT_WRITE, SLOT_CALL):
            key = tuple(params.pop("_slot").split(".", 1))
            entry = m.slots[key]
            if service == SLOT_READ:
                dv = await client.get_node(self._nodes[entry.read]).read_data_value(raise_on_bad_status=False)
                if dv.StatusCode is not None and dv.StatusCode.is_bad():
                    await self._bad(client, dv.StatusCode.value, f"{key[0]}.{key[1]}", server, service)
                return {"value": codec.from_plain(dv.Value.Value if dv.Value is not None else None, entry.encoding)}
            if service == SLOT_WRITE:
                value = params.get("value")
                try:
                    await client.get_node(self._nodes[entry.write]).write_value(
                        ua.DataValue(codec.to_variant(value)))
                except ua.UaStatusCodeError as exc:
                    await self._bad(client, exc.code, f"{key[0]}.{key[1]}", server, service)
                return {"value": value}
            return await self._call(client, entry.method, params, timeout, f"{key[0]}.{key[1]}", server, service)
        entry = m.services.get((server, service))
        if entry is None:
            raise UnknownServiceError(f"the OPC UA mapping {m.name!r} gives no method for {server} {service}")
        return await self._call(client, replace(entry, inputs=entry.inputs or ()), params, timeout,
                                f"{server}.{service}", server, service)

    async def _call(self, client: Client, entry, params: dict, timeout: float | None, what: str, server: str,
                    service: str) -> dict:
        params = dict(params)
        first = params.pop("_first", None)
        inputs = [codec.to_variant(params.pop(n, None)) for n in (entry.inputs or ())]
        if entry.options:
            if timeout is not None:
                params["timeout"] = timeout
            if service == SLOT_CALL and self.deviation_snapshot and self.mapping.deviation:
                params["snapshot"] = dict(self.deviation_snapshot, call=first) if first else self.deviation_snapshot
            inputs.append(ua.Variant(codec.dumps(params), ua.VariantType.String))
        try:
            out = await client.get_node(self._nodes[entry.object]).call_method(self._nodes[entry.call], *inputs)
        except ua.UaStatusCodeError as exc:
            if exc.code in SESSION_GONE:
                raise
            await self._bad(client, exc.code, what, server, service)
        if isinstance(out, list):
            out = out[0] if out else None
        if entry.answer == "json":
            return codec.loads_mapping(out, what=f"answer of {what}") if isinstance(out, str) else {"value": out}
        return {"value": codec.from_plain(out)}

    async def _bad(self, client: Client, status: int, what: str, server: str, service: str) -> None:
        if status in SESSION_GONE:
            raise ua.UaStatusCodeError(status)
        record = None
        if self.mapping.diagnostics:
            try:
                text = await client.get_node(self._nodes[self.mapping.diagnostics]).read_value()
                record = codec.loads_mapping(text, what="diagnostics") if isinstance(text, str) else None
            except Exception:  # noqa: BLE001 - a server without (readable) diagnostics: the status code alone
                record = None
        codec.raise_fault(status, record, what=what, server=server, service=service)

    def has_simulation(self) -> bool:
        """Whether the server is a simulated cell with its control object (``cellsup cell serve``)."""
        with self._lock:
            self.join()
            self._ensure("simulation", "browse")
            return self._submit(self._has_simulation(), self.read_timeout)

    async def _has_simulation(self) -> bool:
        namespaces = await self.client.get_namespace_array()
        node = node_id(f"nsu={self.mapping.namespace or ''};s=simulation", namespaces, self.mapping)
        try:
            await self.client.get_node(node).read_browse_name()
            return True
        except ua.UaStatusCodeError:
            return False

    def simulation(self, request: dict, *, timeout: float | None = None) -> Any:
        """One request of a simulated cell's control object (``cellsup cell serve`` only; the
        supervisor never uses it): provocations, faults, scene resets for tests and training."""
        self.join()
        self._send_deferred()
        with self._lock:
            self._ensure("simulation", str(request.get("name") or request.get("op")))
            return self._submit(self._simulation(request), timeout or self.call_timeout)

    async def _simulation(self, request: dict) -> Any:
        ns = self.mapping.namespace or ""
        namespaces = await self.client.get_namespace_array()
        obj = node_id(f"nsu={ns};s=simulation", namespaces, self.mapping)
        op = request.get("op")
        try:
            if op == "hang":
                await self.client.get_node(obj).call_method(
                    node_id(f"nsu={ns};s=simulation.Hang", namespaces, self.mapping),
                    ua.Variant(float(request["seconds"]), ua.VariantType.Double))
                return None
            if op in ("drop-subscriptions", "expire-sessions"):
                name = "DropSubscriptions" if op == "drop-subscriptions" else "ExpireSessions"
                await self.client.get_node(obj).call_method(
                    node_id(f"nsu={ns};s=simulation.{name}", namespaces, self.mapping))
                return None
            out = await self.client.get_node(obj).call_method(
                node_id(f"nsu={ns};s=simulation.Sim", namespaces, self.mapping),
                ua.Variant(codec.dumps(request), ua.VariantType.String))
        except ua.UaStatusCodeError as exc:
            await self._bad(self.client, exc.code, f"simulation {op}", "simulation", str(op))
        return codec.loads(out[0] if isinstance(out, list) else out, what=f"answer of simulation {op}")

    def bind(self, frames: Any) -> None:
        """Rebind ``frames``: mapped slots read, write and call OPC UA nodes; each controller
        server the frames name is reached through this link."""
        check_against_model(self.mapping, frames)
        servers = set(getattr(frames, "declared_servers", set())) | set(self.mapping.servers())
        for (frame, slot), entry in self.mapping.slots.items():
            res = frames.resolve(frame, slot)
            s = res.slot
            key = {"_slot": f"{frame}.{slot}"}
            if entry.method is not None:
                server = s.method.server if s.method is not None else "opcua"
                new = replace(s, method=Method(server, SLOT_CALL, s.method.args if s.method else (), key,
                                               s.method.timeout if s.method else None))
            else:
                server = (s.if_read or s.if_write).server if (s.if_read or s.if_write) else "opcua"
                new = replace(s, if_read=Demon(server, SLOT_READ, key, "value", s.if_read.timeout if s.if_read else None)
                              if entry.read else None,
                              if_write=Demon(server, SLOT_WRITE, dict(key, value="$value"), "value",
                                             s.if_write.timeout if s.if_write else None) if entry.write else None)
            servers.add(server)
            frames.frames[frame].slots[slot] = new
        frames.changed()
        for name in sorted(servers):
            frames.bind(name, ServerProxy(self, name))

    def missing_nodes(self) -> list[tuple[str, str]]:
        """The mapped ``(what, node)`` pairs the live server lacks."""
        self.join()
        self._ensure("opcua", "browse")
        return self._submit(self._missing(), max(self.read_timeout, 30.0))

    async def _missing(self) -> list[tuple[str, str]]:
        client = self.client
        out = []
        seen: dict[str, bool] = {}
        for what, text in self.mapping.nodes():
            if text not in seen:
                try:
                    await client.get_node(self._nodes[text]).read_browse_name()
                    seen[text] = True
                except ua.UaStatusCodeError:
                    seen[text] = False
            if not seen[text]:
                out.append((what, text))
        return out
