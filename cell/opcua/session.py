"""The OPC UA session under the link: connecting, the event loop thread, reconnecting, faults.

:class:`Session` opens the client session to an endpoint (Basic256Sha256
Sign&Encrypt, a user name and password or the client certificate; security
mode None and an anonymous session only with ``insecure`` on a loopback
endpoint), checks the server's certificate, resolves the mapping's node ids
and subscribes to the low-level monitor's ``deviation`` variable
(:class:`Deviations`). It runs asyncua on one event loop thread of its own;
:meth:`Session.exchange` runs one exchange there within a time limit,
reconnecting first (exponential backoff), and turns link failures into the
cell's named system faults: no answer within the limit is
:class:`~cell.errors.ControllerTimeout`, a dropped connection, a closed
session or a dropped subscription is :class:`~cell.errors.ConnectionLost`.

What is exchanged (slots, services, the simulation's control object) is the
binding's business: :class:`~cell.opcua.link.OpcuaLink`.
"""
from __future__ import annotations

import asyncio
import concurrent.futures
import logging
import threading
import time
from pathlib import Path
from typing import Any

from asyncua import Client, ua
from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

from ..errors import ConnectionLost, ControllerFault, ControllerTimeout
from . import codec
from .errors import OpcuaInputError
from .mapping import DEFAULT_MAPPING, Mapping, builtin_mapping
from .security import APP_URI_CLIENT, Credentials, Pki, check_endpoint, fingerprint

__all__ = ["Session", "Deviations", "EarlyNote", "node_id", "SESSION_GONE"]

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

#: How often the server publishes the deviation notifications (ms): a stopped move's
#: answer waits for its notification, so this bounds the added latency.
PUBLISHING_INTERVAL_MS = 2.0


#: How long the link's event loop waits at most, after handing a stopped move's deviation to
#: the supervisor ahead of the move's answer, before it goes on (see :class:`Deviations`).
QUIET_S = 0.05


class Deviations:
    """The subscription's handler: keeps the monitor's deviation notifications by sequence
    (and by the call that asked for them, when the server names it: :meth:`first`).

    A notification that answers the call the supervisor is waiting for (:meth:`first`) wakes
    it, and the event loop's thread then waits, without the interpreter lock, until the
    supervisor uses the link again (:meth:`resume`) or :data:`QUIET_S` has passed: the
    diagnosis that follows runs without that thread taking turns with it (reading the move's
    answer right behind the notification, asking for the next publication)."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        self.seen: dict[int, dict] = {}
        self.by_call: dict[str, int] = {}    # the call a notification names -> its sequence number
        self.status_changes: list[str] = []
        self.waiting: str | None = None      # the call the supervisor waits on in first()
        self.quiet = threading.Event()
        self.quiet.set()

    def datachange_notification(self, node, val, data) -> None:
        note = codec.from_plain(val, "json") if val else None
        if isinstance(note, dict) and "seq" in note:
            note["received_at"] = time.time()   # when the deviation reached the supervisor
            with self.cond:
                self.seen[int(note["seq"])] = note
                early = isinstance(note.get("call"), str) and isinstance(note.get("answer"), dict)
                if early:
                    self.by_call[note["call"]] = int(note["seq"])
                    if note["call"] == self.waiting:
                        self.quiet.clear()
                self.cond.notify_all()
            if not self.quiet.is_set():
                self.quiet.wait(QUIET_S)
                self.quiet.set()

    def resume(self) -> None:
        """The supervisor uses the link again: the event loop goes on (see the class doc)."""
        self.quiet.set()

    def first(self, fut: concurrent.futures.Future, call: str, timeout: float) -> dict | None:
        """Wait until ``fut`` (the call named ``call``) is answered or a notification naming
        ``call`` arrives, within ``timeout``: that notification (taken out) when it came before
        the answer, else None (the answer came first, or neither within ``timeout``; the
        notification of an answered call is met by :meth:`wait`)."""
        def wake(_f) -> None:
            with self.cond:
                self.cond.notify_all()
        fut.add_done_callback(wake)
        with self.cond:
            self.waiting = call
            try:
                self.cond.wait_for(lambda: fut.done() or call in self.by_call, timeout)
            finally:
                self.waiting = None
            seq = self.by_call.pop(call, None)
            note = self.seen.pop(seq, None) if seq is not None and not fut.done() else None
        if note is None:
            self.resume()
        return note

    def status_change_notification(self, status) -> None:
        self.status_changes.append(str(status))
        log.warning("subscription status change: %s", status)

    def wait(self, seq: int, timeout: float) -> dict | None:
        with self.cond:
            self.cond.wait_for(lambda: seq in self.seen, timeout)
            note = self.seen.pop(seq, None)
            if note is not None and note.get("call") is not None:
                self.by_call.pop(note["call"], None)
            return note


class EarlyNote(dict):
    """A deviation notification that came before the answer of the request that caused it."""


class Session:
    """The client session of one :class:`~cell.opcua.link.OpcuaLink` (see the module doc)."""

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
        self._deviations = Deviations()
        self._subscription = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._lock = threading.RLock()
        # a request answered early by its deviation notification, its own answer still to come
        self._pending: tuple | None = None

    @property
    def connected(self) -> bool:
        return self.client is not None

    @property
    def answer_pending(self) -> bool:
        """Whether a request was answered by its deviation notification and its own answer is
        still to be joined (by the link's next use, :meth:`join`)."""
        return self._pending is not None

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

    async def _connect(self) -> None:
        creds = self.credentials
        # the link's own timeouts decide when a controller is not answering
        client = Client(self.endpoint, timeout=max(self.read_timeout, self.call_timeout) + 5.0)
        client.session_timeout = int(self.session_timeout * 1000)
        client.application_uri = APP_URI_CLIENT
        client.name = client.description = "cellsup supervisor"
        self.server_fingerprint = None
        # a password never goes out without Sign&Encrypt to the pinned certificate: --insecure
        # allows an anonymous session, not a password sent in clear to whoever answers
        if not creds.insecure or creds.certificate or creds.user:
            await self.pki.ensure()
            # set_security asks the endpoint for its certificate (GetEndpoints) and opens the
            # secure channel to that certificate only; it is checked against the one trusted on
            # first use here, before a session exists and before a password is sent
            await client.set_security(SecurityPolicyBasic256Sha256, str(self.pki.cert_path), str(self.pki.key_path),
                                      mode=ua.MessageSecurityMode.SignAndEncrypt)
            cert = client.security_policy.peer_certificate
            self.server_fingerprint = fingerprint(cert) if cert else None
            if self.server_fingerprint:
                self.pki.check_server(self.endpoint, self.server_fingerprint)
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
            namespaces = await client.get_namespace_array()
            self._nodes = {}
            for _what, text in self.mapping.nodes():
                self._nodes[text] = node_id(self.mapping.node_string(text), namespaces, self.mapping)
            if self.mapping.deviation:
                self._deviations = Deviations()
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

    def connect(self) -> "Session":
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
                creds = self.credentials
                mode = "None (no encryption)" if creds.insecure and not (creds.certificate or creds.user) \
                    else "Basic256Sha256 Sign&Encrypt"
                raise OpcuaInputError(f"{self.endpoint} refused the connection: it offers no endpoint with "
                                      f"security mode {mode}", path="--cell", code="UA104") from None
            raise OpcuaInputError(f"{self.endpoint} refused the connection: {exc}", path="--cell",
                                  code="UA104") from None
        log.info("connected to %s (server certificate %s)", self.endpoint, self.server_fingerprint)
        return self

    def _lost(self) -> None:
        """Forget the connection (the next request reconnects)."""
        self._drop_pending()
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

    def exchange(self, server: str, service: str, what: str, limit: float, make, *, first: str | None = None) -> Any:
        """Run the coroutine ``make()`` on the link's loop within ``limit`` seconds, reconnecting
        first when needed; link failures come out as the cell's named system faults.

        ``first``: the name the request gave the server for its deviation notification. When
        that notification arrives before the request's answer, it is returned at once (an
        :class:`EarlyNote`) and the answer is joined by the link's next use (:meth:`join`):
        a fault of that answer (none within ``limit``, a dropped connection) is raised there."""
        with self._lock:
            self.join()
            self._ensure(server, service)
            self.exchanges += 1
            deadline = time.monotonic() + limit
            fut = asyncio.run_coroutine_threadsafe(make(), self._loop)
            if first is not None:
                note = self._deviations.first(fut, first, limit)
                if note is not None:
                    self._pending = (fut, server, service, what, limit, deadline)
                    self.last_status = "ok"
                    return EarlyNote(note)
            answer = self._outcome(fut, max(0.0, deadline - time.monotonic()), server, service, what, limit)
            self.last_status = "ok"
        return answer

    def join(self) -> Any:
        """Wait for the answer of a request whose deviation notification came first (see
        :meth:`exchange`), within what is left of its time limit; its faults are raised here,
        named as that request's. Returns the answer (None when nothing was pending)."""
        with self._lock:
            pending, self._pending = self._pending, None
            if pending is None:
                return None
            self._deviations.resume()
            fut, server, service, what, limit, deadline = pending
            answer = self._outcome(fut, max(0.0, deadline - time.monotonic()), server, service, what, limit)
            self.last_status = "ok"
            return answer

    def _outcome(self, fut: concurrent.futures.Future, timeout: float, server: str, service: str, what: str,
                 limit: float) -> Any:
        """``fut``'s result within ``timeout``; link failures as the cell's named system faults."""
        try:
            try:
                return fut.result(timeout)
            except concurrent.futures.TimeoutError:
                fut.cancel()
                raise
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

    def _drop_pending(self) -> None:
        self._deviations.resume()
        pending, self._pending = self._pending, None
        if pending is not None:
            pending[0].cancel()

    def close(self) -> None:
        self._drop_pending()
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

    def __enter__(self) -> "Session":
        return self.connect()

    def __exit__(self, *exc) -> None:
        self.close()



def node_id(text: str, namespaces: list[str], mapping: Mapping) -> ua.NodeId:
    """The node id of a mapping's node text (``nsu=URI;...`` resolved against the server's namespaces)."""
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
