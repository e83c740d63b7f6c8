"""The OPC UA boundary, measured side by side with the in-process link (not tests).

A served simulated cell (``cellsup cell serve``, in its own process) on a
loopback endpoint, with the default security (Basic256Sha256 Sign&Encrypt,
password login):

- **deviation arrival -> chosen recovery over OPC UA** (target <= 5 ms): the runs
  below, from the deviation notification reaching the supervisor to the recovery
  chosen, with the time of it spent in the stopped move's call after its
  notification arrived (the notification names the call and carries its answer:
  the call returns with it, and the call's own answer is read with the next
  request), in requests to the cell after that (none: the
  notification carries the trace and the sensors, taken beside the controller,
  and the monitor's resets go out after the choice), in the sensor sweep (served
  from the notification) and in the journal's records; and the commit of the
  failure's records, which follows the choice; in process from the operational
  server's return;
- **deviation -> chosen recovery over OPC UA**: supervised runs of the
  pick-and-place plan with a stopped object in the transfer's way; from the
  moment the stopped move's answer leaves the cell (the server's clock; in
  process, the operational server's return) to the supervisor's announcement of
  the chosen recovery (or of none at this level): the deviation's travel (with
  the trace and the sensors), the journal's records, diagnosis and the recovery
  choice. Median, beside the
  same runs on the in-process link;
- **the supervisor's CPU time** in the same runs, from the deviation announced to
  the recovery chosen (its thread's own time: the figure a loaded machine does not
  inflate, for comparing trees side by side), and in process once more with the
  supervisor's thread blocked for a while at the stop, as it is over OPC UA while
  it waits for the cell's answer (a thread that wakes from a wait runs the same
  work on cold caches);
- **slot read through frames + OPC UA** (``feeder_1.part_present``) beside a
  raw asyncua read of the same node on its own session, and the in-process read;
- **sensor sweep** (the ten discrete sensors and the controller's health) in
  one batched Read beside the same slots read one request at a time;
- **guarded move round trip** (``move_wc``, a short move back and forth) through
  frames + OPC UA beside a raw asyncua call of the same method, and in process.

Run ``python bench/bench_opcua.py [--quick]`` or ``python -m bench opcua``.
"""
from __future__ import annotations

import asyncio
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # runnable as a script from anywhere
    sys.path.insert(0, str(ROOT))

REPEAT = 1   # the figures are medians of many measurements within one run
PASSWORD = "bench-password"
NAP_S = 0.03   # the in-process control series: the supervisor's thread blocked this long at the stop


def _port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Served:
    """``cellsup cell serve`` in its own process, as a cell's server would be."""

    def __init__(self, pki: Path) -> None:
        import os
        import subprocess

        self.endpoint = f"opc.tcp://127.0.0.1:{_port()}/cellsup"
        env = dict(os.environ, CELLSUP_OPCUA_PASSWORD=PASSWORD)
        self.proc = subprocess.Popen([sys.executable, "-m", "engine", "cell", "serve", "--endpoint", self.endpoint,
                                      "--pki", str(pki), "--user", "bench"], cwd=ROOT, env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        for line in self.proc.stdout:
            if line.startswith("stop with"):
                return
        raise RuntimeError("the OPC UA server did not start")

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(30)
        self.proc.stdout.close()


def _link(endpoint: str, pki: Path):
    from cell.opcua import Credentials, OpcuaLink

    return OpcuaLink(endpoint, credentials=Credentials(user="bench", password=PASSWORD), pki=pki).connect()


def _timed(obj, name: str, kind: str, spans: list) -> None:
    """Wrap ``obj.name`` so that each call's (kind, start, end) goes into ``spans``."""
    original = getattr(obj, name)

    def wrapper(*args, **kwargs):
        t0 = time.time()
        try:
            return original(*args, **kwargs)
        finally:
            spans.append((kind, t0, time.time()))
    setattr(obj, name, wrapper)


def _latencies(harness, plan, kb, engine, runs: int, answered_at, arrived_at, link=None) -> dict[str, list[float]]:
    """Per failure (ms): ``total`` from the stopped move's answer leaving the cell to the
    recovery chosen (or none at this level); ``arrived`` from that answer to the supervisor
    announcing the deviation (with its trace and sensors); ``decision`` from the deviation's
    arrival at the supervisor (``arrived_at()``) to the recovery chosen, and of that span the
    time in the journal's records (``journal``), in the sensor sweep (``sweep``) and in the
    link's requests (``requests``: the stopped move's own call until its answer came, any
    other request); ``commit``: the commit of the failure's records after the choice."""
    from engine.journal import Journal
    from engine.supervisor.dispatcher import Supervisor

    out: dict[str, list[float]] = {k: [] for k in ("total", "arrived", "decision", "journal", "sweep", "requests",
                                                   "commit", "cpu")}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(runs):
            harness.arm([("object-still", "transfer", {"size": "large", "hardness": "hard", "at": 0.5})])
            harness.reset(plan)
            path = Path(tmp) / f"j{r}.db"
            marks: list[float] = []
            chosen: list[float] = []
            seen: list[float] = []
            spans: list[tuple[str, float, float]] = []

            cpu: list[float] = []

            def observe(kind, text, data):
                if kind == "deviation" and not marks:
                    seen.append(time.time())
                    cpu.append(time.thread_time())
                    marks.append(answered_at())
                    marks.append(arrived_at())
                elif kind in ("recovery", "escalate") and marks and not chosen:
                    chosen.append(time.time())   # the recovery chosen, or none at this level
                    cpu.append(time.thread_time())
            with Journal(path) as journal:
                port = harness.new_port(plan)
                _timed(journal, "record", "journal", spans)
                _timed(journal, "flush", "commit", spans)
                _timed(port, "sensors", "sweep", spans)
                if link is not None:
                    _timed(link, "request", "requests", spans)
                sup = Supervisor(kb, engine, journal=journal, port=port,
                                 before_node=harness.before_node, max_retries=1, seed=r, observer=observe)
                sup.run_plan(plan)
            if marks and chosen and marks[0] is not None and marks[1] is not None:
                start, end = marks[1], chosen[0]
                out["total"].append((end - marks[0]) * 1000.0)
                out["arrived"].append((seen[0] - marks[0]) * 1000.0)
                out["decision"].append((end - start) * 1000.0)
                out["cpu"].append((cpu[1] - cpu[0]) * 1000.0)
                sweeps = [(a, b) for k, a, b in spans if k == "sweep"]
                commits = [b - a for k, a, b in spans if k == "commit" and a >= end]
                out["commit"].append((commits[0] if commits else 0.0) * 1000.0)
                for kind in ("journal", "sweep", "requests"):
                    # a request made by the sweep counts in the sweep only
                    out[kind].append(sum(min(b, end) - max(a, start) for k, a, b in spans
                                         if k == kind and b > start and a < end
                                         and not (kind == "requests" and any(x <= a and b <= y for x, y in sweeps)))
                                     * 1000.0)
    return out


def _in_process(kb, plan, runs: int, nap: float) -> dict[str, list[float]]:
    """:func:`_latencies` on the in-process link, from the operational server's return of the
    stopped move; ``nap`` seconds slept in the supervisor's thread before that return."""
    from engine.clips import Engine
    from engine.supervisor.harness import SimHarness

    local = SimHarness(seed=5)
    stamp: dict[str, float | None] = {"t": None}
    server = local.sim.server
    original = server.request

    def timed(service, **kw):
        ans = original(service, **kw)
        if service == "MOVE_WC" and isinstance(ans, dict) and ans.get("status") == "interrupted":
            if nap:
                time.sleep(nap)
            stamp["t"] = time.time()
        return ans
    server.request = timed
    try:
        return _latencies(local, plan, kb, Engine(kb), runs, lambda: stamp["t"], lambda: stamp["t"])
    finally:
        local.close()


def latency_rows(quick: bool, endpoint: str, pki: Path) -> list[dict]:
    from engine.clips import Engine
    from engine.plans import load_plan
    from engine.supervisor.harness import SimHarness
    from engine.supervisor.remote import RemoteCell
    from kb.loader import load_kb

    kb = load_kb()
    plan = load_plan(ROOT / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    runs = 6 if quick else 20
    local_ = _in_process(kb, plan, runs, 0.0)
    # the same, the supervisor's thread first blocked at the stop as it is over OPC UA (waiting
    # for the cell's answer) instead of running the simulation up to it
    napped = _in_process(kb, plan, runs, NAP_S)
    link = _link(endpoint, pki / "client")
    remote = SimHarness(seed=5, remote=RemoteCell(link))
    try:
        over_ = _latencies(remote, plan, kb, Engine(kb), runs,
                           lambda: (link.last_deviation or {}).get("answered_at"),
                           lambda: (link.last_deviation or {}).get("received_at"), link=link)
    finally:
        remote.close()
    med = statistics.median
    over, in_process = over_["total"], local_["total"]
    parts = (f"the stopped move's call after its notification {med(over_['requests']):.2f} ms, "
             f"sweep {med(over_['sweep']):.2f} ms, journal records {med(over_['journal']):.2f} ms")
    local_parts = f"journal records {med(local_['journal']):.2f} ms, sweep {med(local_['sweep']):.2f} ms"
    rest = med([d - j - w - q for d, j, w, q in zip(over_["decision"], over_["journal"], over_["sweep"],
                                                     over_["requests"])])
    return [{"figure": "latency deviation -> chosen recovery over OPC UA (median, loopback, Sign&Encrypt)",
             "value": med(over), "unit": "ms", "baseline_name": "in-process link, same runs", "baseline": med(in_process),
             "ratio": med(over) / med(in_process),
             "note": f"from the stopped move's answer leaving the cell; {len(over)} failures over OPC UA, "
                     f"{len(in_process)} in process; p90 {sorted(over)[int(0.9 * (len(over) - 1))]:.2f} ms"},
            {"figure": "latency deviation arrival -> chosen recovery over OPC UA (median, loopback, Sign&Encrypt)",
             "value": med(over_["decision"]), "unit": "ms", "baseline_name": "in-process link, same runs",
             "baseline": med(local_["decision"]), "ratio": med(over_["decision"]) / med(local_["decision"]),
             "target": "<= 5 ms", "ok": med(over_["decision"]) <= 5.0,
             "note": f"from the deviation notification reaching the supervisor: of it over OPC UA {parts}, "
                     f"diagnosis, recovery and the rest {rest:.2f} ms; in process {local_parts}; then the "
                     f"commit of the failure's records {med(over_['commit']):.2f} ms over OPC UA, "
                     f"{med(local_['commit']):.2f} ms in process"},
            {"figure": "supervisor's CPU time, deviation announced -> chosen recovery over OPC UA (median)",
             "value": med(over_["cpu"]), "unit": "ms", "baseline_name": "in-process link, same runs",
             "baseline": med(local_["cpu"]), "ratio": med(over_["cpu"]) / max(med(local_["cpu"]), 1e-9),
             "note": "the supervisor thread's own CPU time (time.thread_time) for the diagnosis, the journal's "
                     "records and the recovery choice: what a busy machine does not inflate; in process with "
                     f"the thread blocked {NAP_S * 1000:.0f} ms at the stop first, as over OPC UA: "
                     f"{med(napped['cpu']):.2f} ms"},
            {"figure": "deviation reaches the supervisor over OPC UA (median; notification, trace, sensor sweep)",
             "value": med(over_["arrived"]), "unit": "ms",
             "baseline_name": "in-process link, same runs", "baseline": med(local_["arrived"]),
             "ratio": med(over_["arrived"]) / max(med(local_["arrived"]), 1e-9),
             "note": "from the stopped move's answer leaving the cell to the supervisor announcing the deviation: "
                     "the notification (with the trace and the sensors) and the move's answer"}]


async def _raw(endpoint: str, pki: Path, n: int) -> tuple[float, float]:
    """A plain asyncua client, same security: median read and move call (ms)."""
    from asyncua import Client, ua
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

    from cell.opcua.security import APP_URI_CLIENT, Pki

    p = Pki(pki, "client")
    await p.ensure()
    c = Client(endpoint, timeout=30)
    c.application_uri = APP_URI_CLIENT
    await c.set_security(SecurityPolicyBasic256Sha256, str(p.cert_path), str(p.key_path),
                         mode=ua.MessageSecurityMode.SignAndEncrypt)
    c.set_user("bench")
    c.set_password(PASSWORD)
    async with c:
        idx = await c.get_namespace_index("urn:cellsup:blearn-sim")
        var = c.get_node(ua.NodeId("feeder_1.part_present", idx))
        obj = c.get_node(ua.NodeId("scara_ctrl_1", idx))
        meth = ua.NodeId("scara_ctrl_1.move_wc", idx)
        reads, moves = [], []
        for _ in range(n):
            t0 = time.perf_counter()
            await var.read_value()
            reads.append(time.perf_counter() - t0)
        for k in range(max(4, n // 10)):
            y = 0.05 if k % 2 else 0.1
            t0 = time.perf_counter()
            await obj.call_method(meth, 0.35, y, 0.38, 0.0, "{}")
            moves.append(time.perf_counter() - t0)
    return statistics.median(reads) * 1000, statistics.median(moves) * 1000


def _frames(fs, n: int) -> tuple[float, float]:
    reads, moves = [], []
    for _ in range(n):
        t0 = time.perf_counter()
        fs.get("feeder_1", "part_present")
        reads.append(time.perf_counter() - t0)
    for k in range(max(4, n // 10)):
        y = 0.05 if k % 2 else 0.1
        t0 = time.perf_counter()
        fs.call("scara_1", "move_wc", 0.35, y, 0.38, 0.0)
        moves.append(time.perf_counter() - t0)
    return statistics.median(reads) * 1000, statistics.median(moves) * 1000


def _sweeps(fs, n: int) -> tuple[float, float]:
    """Median ms of the supervisor's sensor sweep (one batched Read) and of the same slots
    and the controller's health read one request at a time."""
    from engine.supervisor.frameport import SENSOR_SLOTS, FramePort

    port = FramePort(fs)
    port.sensors()
    batched, single = [], []
    for _ in range(n):
        t0 = time.perf_counter()
        port.sensors()
        batched.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        for frame, slot in SENSOR_SLOTS.values():
            fs.get(port.tool_frame if frame == "$tool" else frame, slot)
        fs.server(port.monitor).request("CONSULT_SENSOR", sensor="controller")
        single.append(time.perf_counter() - t0)
    return statistics.median(batched) * 1000, statistics.median(single) * 1000


def round_trip_rows(quick: bool, endpoint: str, pki: Path) -> list[dict]:
    from cell.model import load_cell_model
    from cell.sim import SimCell

    n = 100 if quick else 400
    link = _link(endpoint, pki / "client")
    try:
        fs = load_cell_model()
        link.bind(fs)
        read_ua, move_ua = _frames(fs, n)
        sweep, single = _sweeps(fs, n // 4)
    finally:
        link.close()
    read_raw, move_raw = asyncio.run(_raw(endpoint, pki / "raw", n))
    with SimCell(seed=0) as sim:
        fs = load_cell_model()
        sim.bind(fs)
        read_local, move_local = _frames(fs, n)
    return [
        {"figure": "slot read through frames + OPC UA (feeder_1.part_present, median)", "value": read_ua, "unit": "ms",
         "baseline_name": "raw asyncua read of the same node", "baseline": read_raw, "ratio": read_ua / read_raw,
         "note": f"{n} reads; in process {read_local * 1000:.1f} us"},
        {"figure": "sensor sweep over OPC UA (ten sensors and the controller's health, median)", "value": sweep,
         "unit": "ms", "baseline_name": "the same slots read one at a time", "baseline": single,
         "ratio": sweep / single, "note": f"{n // 4} sweeps each way, same session"},
        {"figure": "guarded move round trip through frames + OPC UA (move_wc, median)", "value": move_ua, "unit": "ms",
         "baseline_name": "raw asyncua call of the same method", "baseline": move_raw, "ratio": move_ua / move_raw,
         "note": f"{max(4, n // 10)} moves of 5 cm; in process {move_local:.1f} ms (the simulated move itself)"},
    ]


def run(quick: bool = False) -> list[dict]:
    import logging

    logging.getLogger("asyncua").setLevel(logging.ERROR)
    with tempfile.TemporaryDirectory() as tmp:
        pki = Path(tmp)
        served = _Served(pki / "server")
        try:
            return latency_rows(quick, served.endpoint, pki) + round_trip_rows(quick, served.endpoint, pki)
        finally:
            served.stop()


if __name__ == "__main__":  # pragma: no cover
    quick = "--quick" in sys.argv
    for row in run(quick=quick):
        base = row.get("baseline")
        print(f"{row['figure']}: {row['value']:.3f} {row['unit']}",
              f"| {row.get('baseline_name')}: {base:.3f}" if isinstance(base, float) else "",
              f"| ratio {row['ratio']:.2f}" if row.get("ratio") else "",
              f"| target {row['target']} ok={row.get('ok')}" if row.get("target") else "",
              f"| {row.get('note', '')}")
