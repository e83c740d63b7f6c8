"""The OPC UA link: the cell's frames bound to OPC UA servers through a mapping.

:class:`OpcuaLink` connects to an endpoint (Basic256Sha256 Sign&Encrypt, a
user name and password or the client certificate; security mode None and an
anonymous session only with ``insecure`` on a loopback endpoint), and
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
link as a subscribed change of the monitor's ``deviation`` variable; a move
that was stopped is answered only once that notification has arrived.

>>> link = OpcuaLink("opc.tcp://127.0.0.1:4840/cellsup", credentials=Credentials(insecure=True))
>>> link.endpoint, link.connected
('opc.tcp://127.0.0.1:4840/cellsup', False)
"""
from __future__ import annotations

import asyncio
import concurrent.futures
import logging
import threading
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from asyncua import Client, ua
from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

from ..demons import Demon, Method
from ..errors import ConnectionLost, ControllerFault, ControllerTimeout
from . import codec
from .errors import OpcuaInputError
from .mapping import DEFAULT_MAPPING, Mapping, builtin_mapping
from .security import APP_URI_CLIENT, Credentials, Pki, check_endpoint, fingerprint

__all__ = ["OpcuaLink", "ServerProxy"]

log = logging.getLogger(__name__)

#: Status codes that mean the session or the secure channel is gone: reconnect.
SESSION_GONE = {ua.StatusCodes.BadSessionIdInvalid, ua.StatusCodes.BadSessionClosed,
                ua.StatusCodes.BadSessionNotActivated, ua.StatusCodes.BadSecureChannelClosed,
                ua.StatusCodes.BadSecureChannelIdInvalid, ua.StatusCodes.BadConnectionClosed,
                ua.StatusCodes.BadServerHalted, ua.StatusCodes.BadShutdown}
#: Status codes of a refused session (security mode, identity, password, certificate).
REFUSED = {ua.StatusCodes.BadUserAccessDenied, ua.StatusCodes.BadIdentityTokenRejected,
           ua.StatusCodes.BadIdentityTokenInvalid, ua.StatusCodes.BadSecurityPolicyRejected,
           ua.StatusCodes.BadSecurityModeRejected, ua.StatusCodes.BadCertificateInvalid,
           ua.StatusCodes.BadCertificateUntrusted, ua.StatusCodes.BadSecurityChecksFailed}

SLOT_READ, SLOT_WRITE, SLOT_CALL = "@READ", "@WRITE", "@CALL"
#: How often the server publishes the deviation notifications (ms): a stopped move's
#: answer waits for its notification, so this bounds the added latency.
PUBLISHING_INTERVAL_MS = 2.0


class _Deviations:
    """The subscription's handler: keeps the monitor's deviation notifications by sequence."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        self.seen: dict[int, dict] = {}
        self.status_changes: list[str] = []

    def datachange_notification(self, node, val, data) -> None:
        note = codec.from_plain(val, "json") if val else None
        if isinstance(note, dict) and "seq" in note:
            note["received_at"] = time.time()   # when the deviation reached the supervisor
            with self.cond:
                self.seen[int(note["seq"])] = note
                self.cond.notify_all()

    def status_change_notification(self, status) -> None:
        self.status_changes.append(str(status))
        log.warning("subscription status change: %s", status)

    def wait(self, seq: int, timeout: float) -> dict | None:
        with self.cond:
            self.cond.wait_for(lambda: seq in self.seen, timeout)
            return self.seen.pop(seq, None)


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


class OpcuaLink:
    """A link to a cell's OPC UA server(s) (see the module doc).

    ``mapping``: a :class:`~cell.opcua.mapping.Mapping` or the name of one in the cell model
    (default ``blearn-sim``); ``pki``: the folder of this client's certificate (made on first
    use). Timeouts are in seconds: ``read_timeout`` for reads, writes and services,
    ``call_timeout`` for frame methods (a move runs while the call waits).
    """

    def __init__(self, endpoint: str, *, mapping: Mapping | str = DEFAULT_MAPPING, model=None,
                 credentials: Credentials | None = None, pki: str | Path = "cellsup-pki",
                 read_timeout: float = 5.0, call_timeout: float = 60.0, session_timeout: float = 60.0,
                 deviation_timeout: float = 2.0, reconnect_tries: int = 5, backoff: tuple[float, float] = (0.1, 2.0),
                 connect_timeout: float = 10.0) -> None:
        self.credentials = credentials or Credentials()
        check_endpoint(endpoint, insecure=self.credentials.insecure)
        self.endpoint = endpoint
        self.mapping = mapping if isinstance(mapping, Mapping) else builtin_mapping(mapping, model)
        self.pki = Pki(pki, "client")
        self.read_timeout, self.call_timeout = read_timeout, call_timeout
        self.session_timeout, self.deviation_timeout = session_timeout, deviation_timeout
        self.reconnect_tries, self.backoff, self.connect_timeout = reconnect_tries, backoff, connect_timeout
        self.client: Client | None = None
        self.server_fingerprint: str | None = None
        self.last_status = "ok"
        self.reconnects = 0
        self.exchanges = 0    # OPC UA requests sent for the frames (reads, writes, calls; one batched Read is one)
        self.last_deviation: dict | None = None   # the last deviation notification (with the server's time)
        self._nodes: dict[str, ua.NodeId] = {}
        self._deviations = _Deviations()
        self._subscription = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._lock = threading.RLock()

    @property
    def connected(self) -> bool:
        return self.client is not None

    # -- the event loop thread ------------------------------------------------------------
    def _start_loop(self) -> None:
        if self._loop is None:
            self._loop = asyncio.new_event_loop()
            self._thread = threading.Thread(target=self._loop.run_forever, name="cellsup-opcua", daemon=True)
            self._thread.start()

    def _submit(self, coro, timeout: float):
        fut = asyncio.run_coroutine_threadsafe(coro, self._loop)
        try:
            return fut.result(timeout)
        except concurrent.futures.TimeoutError:
            fut.cancel()
            raise

    # -- connecting ----------------------------------------------------------------------------
    async def _connect(self) -> None:
        creds = self.credentials
        # the link's own timeouts decide when a controller is not answering
        client = Client(self.endpoint, timeout=max(self.read_timeout, self.call_timeout) + 5.0)
        client.session_timeout = int(self.session_timeout * 1000)
        client.application_uri = APP_URI_CLIENT
        client.name = client.description = "cellsup supervisor"
        if not creds.insecure or creds.certificate:
            await self.pki.ensure()
            await client.set_security(SecurityPolicyBasic256Sha256, str(self.pki.cert_path), str(self.pki.key_path),
                                      mode=ua.MessageSecurityMode.SignAndEncrypt)
        if creds.user:
            client.set_user(creds.user)
            client.set_password(creds.password or "")
        elif creds.certificate:
            await client.load_client_certificate(str(self.pki.cert_path))
            await client.load_private_key(self.pki.key_path)
        try:
            await client.connect()
        except BaseException:
            try:
                await client.disconnect()
            except Exception:  # noqa: BLE001 - the connection never opened
                pass
            raise
        try:
            cert = client.security_policy.peer_certificate
            self.server_fingerprint = fingerprint(cert) if cert else None
            if self.server_fingerprint:
                self.pki.check_server(self.endpoint, self.server_fingerprint)
            namespaces = await client.get_namespace_array()
            self._nodes = {}
            for _what, text in self.mapping.nodes():
                self._nodes[text] = _node_id(self.mapping.node_string(text), namespaces, self.mapping)
            if self.mapping.deviation:
                self._deviations = _Deviations()
                params = ua.CreateSubscriptionParameters()
                params.RequestedPublishingInterval = PUBLISHING_INTERVAL_MS
                params.RequestedMaxKeepAliveCount = int(1000 / PUBLISHING_INTERVAL_MS)   # a keep-alive a second
                params.RequestedLifetimeCount = 10 * params.RequestedMaxKeepAliveCount
                params.Priority = 0
                params.PublishingEnabled = True
                params.MaxNotificationsPerPublish = 0
                self._subscription = await client.create_subscription(params, self._deviations)
                try:
                    await self._subscription.subscribe_data_change(
                        client.get_node(self._nodes[self.mapping.deviation]))
                except ua.UaStatusCodeError as exc:
                    # a server without the variable: its moves' answers carry their deviations
                    log.warning("%s has no deviation variable %s (%s)", self.endpoint, self.mapping.deviation,
                                ua.StatusCode(exc.code).name)
        except BaseException:
            await client.disconnect()
            raise
        self.client = client

    def connect(self) -> "OpcuaLink":
        """Connect now (the first connection: a refusal is the user's problem, UA104/UA105)."""
        self._start_loop()
        try:
            self._submit(self._connect(), self.connect_timeout)
        except ua.UaStatusCodeError as exc:
            raise OpcuaInputError(f"{self.endpoint} refused the connection: {ua.StatusCode(exc.code).name} "
                                  f"({_refusal_hint(exc.code, self.credentials)})", path="--cell", code="UA104") from None
        except (OSError, concurrent.futures.TimeoutError, asyncio.TimeoutError) as exc:
            raise OpcuaInputError(f"no OPC UA server answers at {self.endpoint} ({type(exc).__name__}: {exc})",
                                  path="--cell", code="UA105") from None
        except OpcuaInputError as exc:
            if exc.code == "UA107":
                raise OpcuaInputError(str(exc.diagnostics[0].message), path="--cell", code="UA107") from None
            raise
        except Exception as exc:  # noqa: BLE001 - asyncua raises plain exceptions for refused sessions
            if "No matching endpoints" in str(exc):
                mode = "None (no encryption)" if self.credentials.insecure and not self.credentials.certificate \
                    else "Basic256Sha256 Sign&Encrypt"
                raise OpcuaInputError(f"{self.endpoint} refused the connection: it offers no endpoint with "
                                      f"security mode {mode}", path="--cell", code="UA104") from None
            raise OpcuaInputError(f"{self.endpoint} refused the connection: {exc}", path="--cell",
                                  code="UA104") from None
        log.info("connected to %s (server certificate %s)", self.endpoint, self.server_fingerprint)
        return self

    def _lost(self) -> None:
        """Forget the connection (the next request reconnects)."""
        client, self.client = self.client, None
        self._subscription = None
        if client is not None and self._loop is not None:
            try:
                self._submit(_quiet_disconnect(client), 2.0)
            except Exception:  # noqa: BLE001
                pass

    def _ensure(self, server: str, service: str) -> None:
        if self.client is not None:
            return
        self._start_loop()
        delay, cap = self.backoff
        last: BaseException | None = None
        for attempt in range(self.reconnect_tries):
            if attempt:
                time.sleep(delay)
                delay = min(cap, delay * 2)
            try:
                self._submit(self._connect(), self.connect_timeout)
                self.reconnects += 1
                log.warning("reconnected to %s (attempt %d)", self.endpoint, attempt + 1)
                return
            except Exception as exc:  # noqa: BLE001 - any failure to connect counts as a try
                last = exc
                log.info("reconnect %d to %s failed: %s", attempt + 1, self.endpoint, exc)
        self.last_status = "disconnected"
        raise ConnectionLost(f"connection to {server} lost: {self.endpoint} did not answer {self.reconnect_tries} "
                             f"reconnection tries ({type(last).__name__}: {last})", server=server, service=service)

    # -- requests --------------------------------------------------------------------------------
    def request(self, server: str, service: str, *, timeout: float | None = None, **params: Any) -> dict:
        """One request of ``server``'s ``service`` (or a slot operation, see :meth:`bind`)."""
        if service in (SLOT_READ, SLOT_WRITE):
            limit = max(self.read_timeout, timeout or 0.0)
        else:
            limit = self.call_timeout if service == SLOT_CALL else max(self.read_timeout, timeout or 0.0)
        what = params.get("_slot") or f"{server}.{service}"
        answer = self._exchange(server, service, what, limit, lambda: self._request(server, service, timeout, params))
        if isinstance(answer, dict) and "deviation_seq" in answer:
            answer = self._with_deviation(server, service, answer)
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
        return self._exchange(server, SLOT_READ, what, limit, lambda: self._read_many(reads, timeout))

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

    def _exchange(self, server: str, service: str, what: str, limit: float, make) -> Any:
        """Run the coroutine ``make()`` on the link's loop within ``limit`` seconds, reconnecting
        first when needed; link failures come out as the cell's named system faults."""
        with self._lock:
            self._ensure(server, service)
            self.exchanges += 1
            try:
                answer = self._submit(make(), limit)
            except concurrent.futures.TimeoutError:
                # the session may be half-dead now: the next request starts a fresh one
                self.last_status = "timeout"
                self._lost()
                raise ControllerTimeout(f"{server} did not answer {what} within {limit:g} s", server=server,
                                        service=service) from None
            except ControllerFault:
                raise
            except ua.UaStatusCodeError as exc:
                self.last_status = "disconnected"
                self._lost()
                raise ConnectionLost(f"connection to {server} lost during {what}: {ua.StatusCode(exc.code).name}",
                                     server=server, service=service) from None
            except (OSError, ConnectionError, asyncio.CancelledError, asyncio.TimeoutError, RuntimeError) as exc:
                self.last_status = "disconnected"
                self._lost()
                raise ConnectionLost(f"connection to {server} lost during {what} ({type(exc).__name__})",
                                     server=server, service=service) from None
            self.last_status = "ok"
        return answer

    def _with_deviation(self, server: str, service: str, answer: dict) -> dict:
        seq = answer.pop("deviation_seq")
        note = self._deviations.wait(int(seq), self.deviation_timeout)
        if note is None:
            self.last_status = "disconnected"
            self._lost()
            raise ConnectionLost(f"the low-level monitor's deviation {seq} did not reach the supervisor within "
                                 f"{self.deviation_timeout:g} s (subscription lost)", server=server, service=service)
        answer["deviation"] = note["deviation"]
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
            from ..errors import UnknownServiceError

            raise UnknownServiceError(f"the OPC UA mapping {m.name!r} gives no method for {server} {service}")
        return await self._call(client, replace(entry, inputs=entry.inputs or ()), params, timeout,
                                f"{server}.{service}", server, service)

    async def _call(self, client: Client, entry, params: dict, timeout: float | None, what: str, server: str,
                    service: str) -> dict:
        params = dict(params)
        inputs = [codec.to_variant(params.pop(n, None)) for n in (entry.inputs or ())]
        if entry.options:
            if timeout is not None:
                params["timeout"] = timeout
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
            return codec.loads(out) if isinstance(out, str) else {"value": out}
        return {"value": codec.from_plain(out)}

    async def _bad(self, client: Client, status: int, what: str, server: str, service: str) -> None:
        if status in SESSION_GONE:
            raise ua.UaStatusCodeError(status)
        record = None
        if self.mapping.diagnostics:
            try:
                text = await client.get_node(self._nodes[self.mapping.diagnostics]).read_value()
                record = codec.loads(text) if isinstance(text, str) else None
            except Exception:  # noqa: BLE001 - a server without diagnostics: the status code alone
                record = None
        codec.raise_fault(status, record, what=what, server=server, service=service)

    def has_simulation(self) -> bool:
        """Whether the server is a simulated cell with its control object (``cellsup cell serve``)."""
        with self._lock:
            self._ensure("simulation", "browse")
            return self._submit(self._has_simulation(), self.read_timeout)

    async def _has_simulation(self) -> bool:
        namespaces = await self.client.get_namespace_array()
        node = _node_id(f"nsu={self.mapping.namespace or ''};s=simulation", namespaces, self.mapping)
        try:
            await self.client.get_node(node).read_browse_name()
            return True
        except ua.UaStatusCodeError:
            return False

    def simulation(self, request: dict, *, timeout: float | None = None) -> Any:
        """One request of a simulated cell's control object (``cellsup cell serve`` only; the
        supervisor never uses it): provocations, faults, scene resets for tests and training."""
        with self._lock:
            self._ensure("simulation", str(request.get("name") or request.get("op")))
            return self._submit(self._simulation(request), timeout or self.call_timeout)

    async def _simulation(self, request: dict) -> Any:
        ns = self.mapping.namespace or ""
        namespaces = await self.client.get_namespace_array()
        obj = _node_id(f"nsu={ns};s=simulation", namespaces, self.mapping)
        op = request.get("op")
        try:
            if op == "hang":
                await self.client.get_node(obj).call_method(
                    _node_id(f"nsu={ns};s=simulation.Hang", namespaces, self.mapping),
                    ua.Variant(float(request["seconds"]), ua.VariantType.Double))
                return None
            if op in ("drop-subscriptions", "expire-sessions"):
                name = "DropSubscriptions" if op == "drop-subscriptions" else "ExpireSessions"
                await self.client.get_node(obj).call_method(
                    _node_id(f"nsu={ns};s=simulation.{name}", namespaces, self.mapping))
                return None
            out = await self.client.get_node(obj).call_method(
                _node_id(f"nsu={ns};s=simulation.Sim", namespaces, self.mapping),
                ua.Variant(codec.dumps(request), ua.VariantType.String))
        except ua.UaStatusCodeError as exc:
            await self._bad(self.client, exc.code, f"simulation {op}", "simulation", str(op))
        return codec.loads(out[0] if isinstance(out, list) else out)

    # -- binding -----------------------------------------------------------------------------------
    def bind(self, frames: Any) -> None:
        """Rebind ``frames``: mapped slots read, write and call OPC UA nodes; each controller
        server the frames name is reached through this link."""
        from .mapping import check_against_model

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

    def close(self) -> None:
        client, self.client = self.client, None
        if self._loop is not None:
            if client is not None:
                try:
                    self._submit(_quiet_disconnect(client), 5.0)
                except Exception:  # noqa: BLE001
                    pass
            self._loop.call_soon_threadsafe(self._loop.stop)
            if self._thread is not None:
                self._thread.join(5.0)
            self._loop.close()
            self._loop = None

    def __enter__(self) -> "OpcuaLink":
        return self.connect()

    def __exit__(self, *exc) -> None:
        self.close()

    # -- browsing ------------------------------------------------------------------------------------
    def missing_nodes(self) -> list[tuple[str, str]]:
        """The mapped ``(what, node)`` pairs the live server lacks."""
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


def _node_id(text: str, namespaces: list[str], mapping: Mapping) -> ua.NodeId:
    if text.startswith("nsu="):
        uri, _, rest = text[4:].partition(";")
        if uri not in namespaces:
            # the server lacks the namespace: a node id no server has, reported by browsing
            return ua.NodeId.from_string(f"ns=65535;{rest}")
        text = f"ns={namespaces.index(uri)};{rest}"
    try:
        return ua.NodeId.from_string(text)
    except Exception as exc:  # noqa: BLE001 - asyncua raises several types for a malformed id
        raise OpcuaInputError(f"mapping {mapping.name!r}: {text!r} is not a node id ({exc})", path=mapping.path,
                              code="UA110") from None


async def _quiet_disconnect(client: Client) -> None:
    try:
        await asyncio.wait_for(client.disconnect(), 2.0)
    except Exception:  # noqa: BLE001 - the server may be gone already
        try:
            client.disconnect_socket()
        except Exception:  # noqa: BLE001
            pass


def _refusal_hint(code: int, creds: Credentials) -> str:
    if code in (ua.StatusCodes.BadUserAccessDenied, ua.StatusCodes.BadIdentityTokenInvalid):
        return "wrong user name or password, or a client certificate the server does not trust"
    if code == ua.StatusCodes.BadIdentityTokenRejected:
        return "the server does not accept this kind of login (anonymous logins need --insecure on both sides)"
    if code in (ua.StatusCodes.BadSecurityPolicyRejected, ua.StatusCodes.BadSecurityModeRejected):
        return "the server does not offer this security mode"
    return "see the server's log"
