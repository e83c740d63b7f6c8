"""The simulated B-LEARN cell served over OPC UA (``cellsup cell serve``).

The address space is generated from the cell model (``kb/cell/``), through
:func:`cell.opcua.mapping.generate_mapping`:

- an object per device (``scara_1``, ``scara_ctrl_1``, ``gripper_1``,
  ``tool_magazine_1``, ``feeder_1``, ``fixture_1``, ``ft_sensor_1`` ...), with a
  variable per demon-backed slot (a Read asks the device, as an if-read demon
  does; a Write commands it) and a method per method slot (``move_wc``,
  ``grip``, ``exchange_tool``, ``feed`` ...: positional arguments, then an
  ``options`` JSON text; the answer is JSON text);
- an object per controller server, ``operational_server`` and
  ``low_level_monitor``, with a method per service (``MOVE_WC``,
  ``DEFINE_PROFILE``, ``MONITOR_PROFILE``, ``GET_BEHAVIOR`` ...: one ``params``
  JSON text in, the answer out). The monitor's ``deviation`` variable changes
  (a subscription sees it) each time the 1 kHz-style check beside the
  controller stops a move: it holds the deviation and the move's sequence
  number; the trace is read with ``GET_BEHAVIOR``;
- ``cell.last_fault``: the details of the last controller fault (a call or read
  that failed answers a Bad status code; this says which fault and why);
- ``simulation``: the simulation-only control object (provocations, faults,
  scene resets for tests and training). A supervisor never uses it.

Methods run on one worker thread, so the server keeps answering (keep-alives,
publishing) while a move runs; reads and writes of variables run at once; a
lock keeps any two uses of the simulation apart.

Security (see :mod:`cell.opcua.security`): Basic256Sha256 Sign&Encrypt only,
user name/password or certificate login; ``insecure`` (loopback only) adds
security mode None and anonymous login.
"""
from __future__ import annotations

import asyncio
import hmac
import logging
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Callable

from asyncua import Server, ua
from asyncua.crypto import uacrypto
from asyncua.crypto.permission_rules import User, UserRole
from asyncua.server.user_managers import UserManager

from ..errors import ControllerFault
from ..model import load_cell_model
from ..opcua import codec
from ..opcua.control import SIM_ATTRIBUTES, SIM_CALLS
from ..opcua.mapping import SIM_NAMESPACE, Mapping, generate_mapping
from ..opcua.security import Pki, check_endpoint
from .faults import Provocation
from .scene import SimCell

__all__ = ["CellServer", "serve", "SIM_CALLS", "DEFAULT_ENDPOINT"]

log = logging.getLogger(__name__)

DEFAULT_ENDPOINT = "opc.tcp://127.0.0.1:4840/cellsup"

class _Users(UserManager):
    """Who may open a session: the named users with their passwords, the trusted client
    certificates, and (insecure servers only) anonymous clients."""

    def __init__(self, users: dict[str, str], pki: Pki, anonymous: bool) -> None:
        self.users = dict(users)
        self.pki = pki
        self.anonymous = anonymous

    @property
    def trusted(self) -> list[bytes]:
        """The trusted client certificates, read at each login (a certificate put in
        ``trusted/`` is accepted without restarting the server)."""
        from cryptography import x509

        from kb.fileio import read_regular

        out = []
        for p in self.pki.trusted_certificates():
            try:  # a link, a FIFO or a damaged file is left out, never followed, blocked on or raised
                data = read_regular(p)
                if data is not None and p.suffix == ".pem":
                    data = uacrypto.der_from_x509(x509.load_pem_x509_certificate(data))
            except (OSError, ValueError) as exc:
                log.warning("trusted certificate %s left out: %s", p, exc)
                continue
            if data is not None:
                out.append(data)
        return out

    def get_user(self, iserver, username=None, password=None, certificate=None):
        if username is not None:
            expected = self.users.get(username)
            given = password.decode() if isinstance(password, bytes) else (password or "")
            if expected is not None and hmac.compare_digest(expected.encode(), given.encode()):
                return User(role=UserRole.User, name=username)
            log.warning("refused login of user %r", username)
            return None
        # Without a user name the identity is the X509 token's certificate (checked by its
        # signature before this is called) or, for an anonymous token, the channel's peer
        # certificate; anonymous tokens reach here only on an insecure server.
        if certificate:
            der = certificate if isinstance(certificate, bytes) else uacrypto.der_from_x509(certificate)
            if der in self.trusted:
                return User(role=UserRole.User, name="certificate")
        if self.anonymous:
            return User(role=UserRole.User, name="anonymous")
        if certificate:
            log.warning("refused certificate login (certificate not trusted)")
            return None
        log.warning("refused anonymous login")
        return None


def _arguments(names: list[str], types: dict[str, int] | None = None) -> list[ua.Argument]:
    out = []
    for n in names:
        a = ua.Argument()
        a.Name = n
        a.DataType = ua.NodeId((types or {}).get(n, ua.ObjectIds.BaseDataType))
        a.ValueRank = -2 if a.DataType == ua.NodeId(ua.ObjectIds.BaseDataType) else -1
        a.Description = ua.LocalizedText(n)
        out.append(a)
    return out


class CellServer:
    """The simulated cell (a :class:`~cell.sim.SimCell`) behind an OPC UA server.

    ``await start()`` builds the cell and the address space and opens the endpoint;
    ``await stop()`` closes both. ``users`` maps user names to passwords.
    """

    def __init__(self, endpoint: str = DEFAULT_ENDPOINT, *, seed: int = 0, gui: bool = False,
                 pki: str | Path = "cellsup-pki", users: dict[str, str] | None = None, insecure: bool = False,
                 request_timeout: float = 1.0, model: list[str] | None = None) -> None:
        check_endpoint(endpoint, insecure=insecure, option="--endpoint")
        self.endpoint = endpoint
        self.seed, self.gui, self.insecure = seed, gui, insecure
        self.pki = Pki(pki, "server")
        self.users = dict(users or {})
        self.request_timeout = request_timeout
        self.model = model
        self.server: Server | None = None
        self.sim = None
        self.frames = None
        self.mapping: Mapping | None = None
        self.idx = 2
        self._worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="cellsup-sim")
        self._sim_lock = threading.Lock()   # one user of the simulation at a time
        self._fault_seq = 0
        self.last_fault: dict | None = None
        self._deviation_seq = 0
        self._hang_until = 0.0
        self._hold_stopped = 0.0   # seconds the next stopped move's answer waits behind its notification
        self.calls = 0

    # -- the simulation thread -----------------------------------------------------------
    async def _run(self, fn: Callable, *args: Any, **kwargs: Any) -> Any:
        """Simulation work that may take a while (a move), on the worker thread."""
        def locked():
            with self._sim_lock:
                return fn(*args, **kwargs)
        return await asyncio.get_running_loop().run_in_executor(self._worker, locked)

    def _run_sync(self, fn: Callable, *args: Any) -> Any:
        """A quick read or write, right here (a Read callback cannot wait for the worker
        without blocking the loop anyway); the lock keeps it apart from a running move."""
        if self.gui:   # the PyBullet window belongs to the worker thread that opened it
            return self._worker.submit(fn, *args).result()
        with self._sim_lock:
            return fn(*args)

    def _build(self) -> None:
        self.sim = SimCell(seed=self.seed, gui=self.gui)
        self.frames = load_cell_model(self.model, request_timeout=self.request_timeout)
        self.sim.bind(self.frames)

    def _servers(self) -> dict[str, Any]:
        return {"operational_server": self.sim.server, "low_level_monitor": self.sim.monitor}

    # -- faults ----------------------------------------------------------------------------
    def _record(self, exc: BaseException) -> ua.StatusCode:
        """Keep the details of ``exc`` for ``cell.last_fault``; the Bad status code it answers."""
        self._fault_seq += 1
        self.last_fault = codec.fault_record(exc, self._fault_seq)
        if not isinstance(exc, (ControllerFault, ValueError, KeyError, TypeError)):
            log.error("unexpected error in the simulated cell: %r", exc)
        return ua.StatusCode(self.last_fault["status"])

    async def _fault(self, exc: BaseException) -> ua.StatusCode:
        return self._record(exc)

    def _node(self, name: str) -> ua.NodeId:
        return ua.NodeId(name, self.idx)

    async def _hang(self) -> None:
        # "not answering": the control object asked the server to hold every answer
        while time.monotonic() < self._hang_until:
            await asyncio.sleep(0.01)

    # -- address space -----------------------------------------------------------------------
    async def start(self) -> None:
        await self.pki.ensure()
        await self._run(self._build)
        services = {name: s.services() for name, s in self._servers().items()}
        self.mapping = generate_mapping(self.frames, services)
        srv = Server(user_manager=_Users(self.users, self.pki, anonymous=self.insecure))
        await srv.init()
        srv.set_endpoint(self.endpoint)
        srv.set_server_name("cellsup simulated B-LEARN cell")
        await srv.set_application_uri(self.pki.app_uri)
        policies = [ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt]
        tokens = [ua.UserNameIdentityToken, ua.X509IdentityToken]
        if self.insecure:
            policies.append(ua.SecurityPolicyType.NoSecurity)
            tokens.append(ua.AnonymousIdentityToken)
        srv.set_security_policy(policies)
        srv.set_identity_tokens(tokens)
        await srv.load_certificate(str(self.pki.cert_path))
        await srv.load_private_key(str(self.pki.key_path))
        self.server = srv
        self.idx = await srv.register_namespace(SIM_NAMESPACE)
        await self._populate()
        await srv.start()
        log.info("serving the simulated cell at %s", self.endpoint)

    async def _object(self, name: str):
        return await self.server.nodes.objects.add_object(self._node(name), ua.QualifiedName(name, self.idx))

    async def _populate(self) -> None:
        m = self.mapping
        objects: dict[str, Any] = {}

        async def obj(name: str):
            if name not in objects:
                objects[name] = await self._object(name)
            return objects[name]

        for (frame, slot), entry in m.slots.items():
            parent = await obj(frame)
            if entry.method is not None:
                method = self.frames.resolve(frame, slot).slot.method
                await parent.add_method(self._node(entry.method.call), ua.QualifiedName(slot, self.idx),
                                        self._frame_method(frame, slot), _arguments([*method.args, "options"],
                                                                                    {"options": ua.ObjectIds.String}),
                                        _arguments(["answer"], {"answer": ua.ObjectIds.String}))
                continue
            var = await parent.add_variable(self._node(entry.read or entry.write), ua.QualifiedName(slot, self.idx),
                                            ua.Variant(None, ua.VariantType.Null),
                                            datatype=ua.NodeId(ua.ObjectIds.BaseDataType))
            await var.write_value_rank(-2)
            if entry.read:
                self.server.set_attribute_value_callback(var.nodeid, self._reader(frame, slot))
            if entry.write:
                await var.set_writable()
                self.server.set_attribute_value_setter(var.nodeid, self._writer(frame, slot))
        for (server, service), entry in m.services.items():
            parent = await obj(server)
            await parent.add_method(self._node(entry.call), ua.QualifiedName(service, self.idx),
                                    self._service(server, service), _arguments(["params"], {"params": ua.ObjectIds.String}),
                                    _arguments(["answer"], {"answer": ua.ObjectIds.String}))
        monitor = await obj("low_level_monitor")
        self.deviation_node = await monitor.add_variable(self._node(m.deviation), ua.QualifiedName("deviation", self.idx),
                                                         "", varianttype=ua.VariantType.String)
        cell = await obj("cell")
        diag = await cell.add_variable(self._node(m.diagnostics), ua.QualifiedName("last_fault", self.idx), "",
                                       varianttype=ua.VariantType.String)
        self.server.set_attribute_value_callback(
            diag.nodeid, lambda nodeid, attr: ua.DataValue(ua.Variant(codec.dumps(self.last_fault), ua.VariantType.String)))
        sim = await obj("simulation")
        await sim.add_method(self._node("simulation.Sim"), ua.QualifiedName("Sim", self.idx), self._sim_call,
                             _arguments(["request"], {"request": ua.ObjectIds.String}),
                             _arguments(["answer"], {"answer": ua.ObjectIds.String}))
        await sim.add_method(self._node("simulation.Hang"), ua.QualifiedName("Hang", self.idx), self._sim_hang,
                             _arguments(["seconds"], {"seconds": ua.ObjectIds.Double}), [])
        await sim.add_method(self._node("simulation.ExpireSessions"), ua.QualifiedName("ExpireSessions", self.idx),
                             self._sim_expire, [], [])
        await sim.add_method(self._node("simulation.DropSubscriptions"), ua.QualifiedName("DropSubscriptions", self.idx),
                             self._sim_drop, [], [])

    def _reader(self, frame: str, slot: str):
        def read(nodeid, attr):
            if time.monotonic() < self._hang_until:
                time.sleep(max(0.0, self._hang_until - time.monotonic()))
            try:
                value = self._run_sync(self.frames.get, frame, slot)
            except Exception as exc:  # noqa: BLE001 - every failure becomes a Bad status + record
                return ua.DataValue(StatusCode=self._record(exc))
            return ua.DataValue(codec.to_variant(value))
        return read

    def _writer(self, frame: str, slot: str):
        def write(node, attr, datavalue):
            value = codec.from_plain(datavalue.Value.Value)
            try:
                self._run_sync(self.frames.set, frame, slot, value)
            except Exception as exc:  # noqa: BLE001
                raise ua.UaStatusCodeError(self._record(exc).value) from None
        return write

    async def _answer(self, fn: Callable, *args: Any, call: str | None = None, **kwargs: Any):
        """``fn``'s answer, on the worker. A stopped move's deviation is written to the
        monitor's ``deviation`` variable first; ``call``, the name the client gave the call,
        goes into that notification with the call's whole answer (the client may go on from
        the notification before the answer reaches it)."""
        await self._hang()
        self.calls += 1
        try:
            answer = await self._run(fn, *args, **kwargs)
        except Exception as exc:  # noqa: BLE001
            return await self._fault(exc)
        if isinstance(answer, dict) and answer.get("status") == "interrupted" and answer.get("deviation"):
            # the deviation found beside the controller: a status change subscribers see
            self._deviation_seq += 1
            answer = dict(answer)
            note = {"seq": self._deviation_seq, "deviation": answer["deviation"], "samples": answer.get("samples"),
                    "answered_at": time.time()}
            snapshot = answer.pop("snapshot", None)
            if snapshot is not None:
                note["snapshot"] = snapshot
            answer["deviation_seq"] = self._deviation_seq
            if call is not None:
                note["call"], note["answer"] = call, answer
            await self.server.write_attribute_value(self.deviation_node.nodeid,
                                                    ua.DataValue(ua.Variant(codec.dumps(note), ua.VariantType.String)))
            if self._hold_stopped:
                # provoked (control object): the answer is late after its notification went out
                held, self._hold_stopped = self._hold_stopped, 0.0
                await asyncio.sleep(held)
        return [ua.Variant(codec.dumps(answer), ua.VariantType.String)]

    def _frame_method(self, frame: str, slot: str):
        async def handler(parent, *inputs):
            values = [codec.from_plain(v.Value if isinstance(v, ua.Variant) else v) for v in inputs]
            args, options = values[:-1], (values[-1] if values else None)
            kwargs = codec.loads(options) if isinstance(options, str) else (options or {})
            while args and args[-1] is None:   # trailing arguments not given
                args.pop()
            wanted = kwargs.pop("snapshot", None)
            call = wanted.pop("call", None) if isinstance(wanted, dict) else None

            def run():
                answer = self.frames.call(frame, slot, *args, **kwargs)
                if wanted and isinstance(answer, dict) and answer.get("status") == "interrupted" \
                        and answer.get("deviation"):
                    answer = dict(answer, snapshot=self._snapshot(wanted))
                return answer
            return await self._answer(run, call=str(call) if call is not None else None)
        return handler

    def _snapshot(self, wanted: dict) -> dict | None:
        """What the supervisor asked to have with a deviation, taken beside the controller at
        detection time (on the worker, the move just stopped): ``wanted["slots"]``
        (``[frame, slot]``: each slot's value, as a Read gives it) and ``wanted["requests"]``
        (``[server, service, params]``: each answer). None when one of them fails: the
        supervisor then asks for each itself, and meets the fault there."""
        try:
            slots = [self.frames.get(str(f), str(s)) for f, s in wanted.get("slots") or []]
            answers = [self._servers()[str(srv)].request(str(svc), **dict(params or {}))
                       for srv, svc, params in wanted.get("requests") or []]
        except Exception as exc:  # noqa: BLE001 - the supervisor's own request meets it
            log.info("no deviation snapshot: %r", exc)
            return None
        return {"slots": [[f, s, v] for (f, s), v in zip(wanted.get("slots") or [], slots)],
                "requests": answers}

    def _service(self, server: str, service: str):
        async def handler(parent, params):
            p = codec.loads(params.Value if isinstance(params, ua.Variant) else params) or {}
            timeout = p.pop("timeout", None)
            # looked up per call: a restarted simulation has new servers
            return await self._answer(lambda: self._servers()[server].request(service, timeout=timeout, **p))
        return handler

    # -- the simulation-only control object ----------------------------------------------------
    def _sim(self, request: dict) -> Any:
        op, name = request.get("op"), request.get("name")
        if op == "get" and name in SIM_ATTRIBUTES:
            return getattr(self.sim, name)
        if op == "set" and name in SIM_ATTRIBUTES:
            setattr(self.sim, name, request.get("value"))
            return None
        if op == "setitem" and name in SIM_ATTRIBUTES:
            getattr(self.sim, name)[request["key"]] = request.get("value")
            return None
        if op == "call" and name in SIM_CALLS:
            args = list(request.get("args") or [])
            kwargs = dict(request.get("kwargs") or {})
            if name == "arm_for_move" and isinstance(args[0], dict):
                args[0] = Provocation.make(args[0]["kind"], **args[0].get("params", {}))
            return getattr(self.sim, name)(*args, **kwargs)
        if op == "hold-stopped-answer":
            # the next stopped move's answer leaves this long after its deviation notification
            # (a server that hangs or dies between the two)
            self._hold_stopped = float(request["seconds"])
            return None
        if op == "restart":
            # a fresh simulated cell from a seed, as a new in-process cell would be
            self.sim.close()
            self.seed = int(request.get("seed", self.seed))
            self._build()
            return None
        if op == "plan":
            return self.sim.server.plan(*request.get("args", []))
        if op == "episode":
            # one training episode, drawn and run here as `cellsup train` does in its own process
            from .episodes import run_episode
            from .faults import draw_provocation

            operation = str(request["operation"])
            if "provocation" in request:   # the one the harness drew
                p = request["provocation"]
                prov = Provocation.make(p["kind"], **(p.get("params") or {})) if p else None
            else:
                prov = draw_provocation(self.sim.rng, operation, kinds=request.get("kinds"),
                                        nominal_share=float(request.get("nominal_share", 0.25)))
            return run_episode(self.sim, operation, prov)
        if op == "node-run":
            # the ground truth of a node run, labelled here where the simulation is
            from .node_truth import label_node_run, open_node_run

            if request.get("phase") == "open":
                return open_node_run(self.sim)
            provoked = [(Provocation.make(p["kind"], **(p.get("params") or {})), armed)
                        for p, armed in request.get("provoked") or []]
            return label_node_run(self.sim, request["opened"], operation=str(request["operation"]),
                                  motion=bool(request.get("motion")), target=request.get("target"),
                                  provoked=provoked)
        raise ValueError(f"the simulation control object offers no {op} {name!r}")

    async def _sim_call(self, parent, request):
        text = request.Value if isinstance(request, ua.Variant) else request
        try:
            answer = await self._run(self._sim, codec.loads(text))
        except Exception as exc:  # noqa: BLE001
            return await self._fault(exc)
        if hasattr(answer, "__dataclass_fields__"):
            answer = {k: getattr(answer, k) for k in answer.__dataclass_fields__}
        return [ua.Variant(codec.dumps(answer), ua.VariantType.String)]

    async def _sim_hang(self, parent, seconds):
        s = seconds.Value if isinstance(seconds, ua.Variant) else seconds
        self._hang_until = time.monotonic() + float(s)
        return []

    async def _sim_expire(self, parent):
        async def expire() -> None:
            await asyncio.sleep(0.2)   # after this call's answer has gone out
            for session in list(self.server.iserver._external_sessions.values()):
                await session.close_session()
            log.info("closed every session, as a session timeout does")
        asyncio.get_running_loop().create_task(expire())
        return []

    async def _sim_drop(self, parent):
        subs = self.server.iserver.subscription_service.subscriptions
        ids = list(subs)
        await self.server.iserver.subscription_service.delete_subscriptions(ids)
        log.info("dropped %d subscriptions", len(ids))
        return []

    async def stop(self) -> None:
        if self.server is not None:
            await self.server.stop()
            self.server = None
        if self.sim is not None:
            await self._run(self.sim.close)
            self.sim = None
        self._worker.shutdown(wait=True)

    def fingerprint(self) -> str:
        return self.pki.fingerprint()


def serve(endpoint: str = DEFAULT_ENDPOINT, *, ready: Callable[[CellServer], None] | None = None,
          stop: threading.Event | None = None, **kwargs: Any) -> None:
    """Run a :class:`CellServer` until ``stop`` is set (or the process is interrupted)."""

    async def main() -> None:
        cs = CellServer(endpoint, **kwargs)
        await cs.start()
        try:
            if ready is not None:
                ready(cs)
            while stop is None or not stop.is_set():
                await asyncio.sleep(0.1)
        finally:
            await cs.stop()

    try:
        asyncio.run(main())
    except KeyboardInterrupt:
        pass
