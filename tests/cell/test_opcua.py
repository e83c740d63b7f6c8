"""The cell boundary over OPC UA: `cellsup cell serve` processes on 127.0.0.1, the real
asyncua client link, the real CLIPS supervisor and SQLite journals.

Every server binds an ephemeral loopback port and is stopped by its fixture.
"""
from __future__ import annotations

import json
import os
import shutil
import re
import sqlite3
import subprocess
import sys
import threading

import pytest

from cell.model import load_cell_model
from cell.opcua import Credentials, OpcuaLink
from cell.opcua.errors import OpcuaInputError
from cell.opcua.mapping import builtin_mapping, generate_mapping
from cell.errors import ConnectionLost, ControllerTimeout

from .opcua_helpers import PASSWORD, ROOT, Served

pytestmark = pytest.mark.slow

PLAN = str(ROOT / "examples" / "plans" / "pick-and-place.yaml")
ANSWERS = str(ROOT / "examples" / "operator-answers.yaml")


@pytest.fixture(scope="module")
def pki(tmp_path_factory):
    return tmp_path_factory.mktemp("pki")


@pytest.fixture(scope="module")
def served(pki):
    """A server that also takes insecure (loopback) sessions, and user op."""
    s = Served(pki / "server", insecure=True)
    yield s
    s.stop()


@pytest.fixture(scope="module")
def secure(pki):
    """A secure-only server: Basic256Sha256 Sign&Encrypt, user op or a trusted certificate."""
    s = Served(pki / "secure", insecure=False)
    yield s
    s.stop()


def _cli(*args, env=None, timeout=300):
    e = dict(os.environ, **(env or {}))
    return subprocess.run([sys.executable, "-m", "engine", *args], cwd=ROOT, env=e, capture_output=True, text=True,
                          timeout=timeout)


def _link(endpoint, **kw):
    import tempfile

    kw.setdefault("credentials", Credentials(insecure=True))
    kw.setdefault("pki", tempfile.mkdtemp(prefix="cellsup-pki-"))
    return OpcuaLink(endpoint, **kw)


# -- the mapping --------------------------------------------------------------------------------

def test_shipped_mapping_is_the_one_the_server_generates():
    # kb/cell/blearn-opcua.yaml is the generated address space written out: a user reads it as
    # the example of a mapping, and the client binds with it
    from cell.sim.low_level_monitor import LowLevelMonitor
    from cell.sim.operational_server import OperationalServer

    def services(cls):
        return sorted(n[4:].upper() for n in dir(cls) if n.startswith("svc_"))

    generated = generate_mapping(load_cell_model(), {"operational_server": services(OperationalServer),
                                                     "low_level_monitor": services(LowLevelMonitor)})
    assert builtin_mapping("blearn-sim").to_plain() == generated.to_plain()


def test_generic_robot_mapping_loads_and_fits_the_cell_model():
    from cell.opcua.mapping import check_against_model

    m = builtin_mapping("generic-robot")
    check_against_model(m, load_cell_model())
    assert m.slots[("scara_1", "current_position")].read.startswith("ns=")
    assert m.slots[("scara_ctrl_1", "move_wc")].method.answer == "value"


def test_cell_model_still_loads_with_the_mapping_files():
    fs = load_cell_model()
    assert fs.get("scara_ctrl_1", "controls") == ["scara_1"]


# -- supervising through OPC UA ------------------------------------------------------------------

def _journal(path):
    """Every journal row without its wall-clock timestamps (the only thing allowed to differ)."""
    db = sqlite3.connect(path)
    out = {}
    for (table,) in db.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"):
        # the ground truth too: labelled by the same labeller where the simulation is
        cols = [r[1] for r in db.execute(f"PRAGMA table_info({table})")]
        keep = [c for c in cols if c not in ("time", "started", "finished")]
        out[table] = db.execute(f"SELECT {', '.join(keep)} FROM {table} ORDER BY rowid").fetchall()
    db.close()
    return out


def test_serve_prints_its_endpoint_and_certificate_fingerprint(served):
    banner = "".join(served.banner)
    assert f"serving the simulated cell (seed 0) at {served.endpoint}" in banner
    assert re.search(r"server certificate \S+ SHA-256 ([0-9A-F]{2}:){31}[0-9A-F]{2}", banner), banner
    assert "stop with Ctrl-C" in banner


@pytest.mark.slow
def test_same_plan_seed_provocations_give_the_same_journal(served, tmp_path):
    common = [PLAN, "--seed", "3", "--nominal-runs", "2", "--provoke", "object-still@approach-ungrasp",
              "--operator", ANSWERS, "--json"]
    local = _cli("run", *common, "--journal", str(tmp_path / "local.db"))
    assert local.returncode == 0, local.stderr
    remote = _cli("run", *common, "--journal", str(tmp_path / "remote.db"), "--cell", served.endpoint, "--insecure",
                  "--pki", str(tmp_path / "client"))
    assert remote.returncode == 0, remote.stderr
    a, b = _journal(tmp_path / "local.db"), _journal(tmp_path / "remote.db")
    # the provoked object was met, diagnosed and recovered or escalated: something to compare
    assert a["deviations"] and a["diagnoses"]
    # the truth was labelled over OPC UA as in process: the provoked object is a real failure
    cols = [r[1] for r in sqlite3.connect(tmp_path / "remote.db").execute("PRAGMA table_info(truth)")]
    rows = [dict(zip([c for c in cols if c not in ("time", "started", "finished")], r)) for r in b["truth"]]
    hit = next(r for r in rows if r["node"] == "approach-ungrasp" and r["attempt"] == 0)
    assert hit["failure"] and hit["cause"] == "unexpected-stopped-object" and hit["event"] is not None
    assert json.loads(hit["data"])["provoked"][0]["kind"] == "object-still"
    assert a["truth"] == b["truth"]
    assert a == b
    ra, rb = json.loads(local.stdout), json.loads(remote.stdout)
    assert ra["status"] == rb["status"]


def _stopped_move(link):
    """The frames bound to ``link``, and a move the monitor beside the controller stopped (a
    condition ``always`` that holds on the first sample, still evaluated): frames, monitor, answer."""
    fs = load_cell_model(request_timeout=1.0)
    link.bind(fs)
    mon = fs.server("low_level_monitor")
    mon.request("DEFINE_CONDITION", name="always", channel="force", op=">", threshold=-1.0)
    mon.request("START_EVALUATION", name="always")
    return fs, mon, fs.call("scara_1", "move_wc", 0.35, 0.1, 0.38, 0.0)


def test_deviation_arrives_by_subscription_with_its_trace(served):
    with _link(served.endpoint) as link:
        try:
            fs, mon, ans = _stopped_move(link)
        finally:
            link.request("low_level_monitor", "STOP_EVALUATION", name="always")
        assert ans["status"] == "interrupted" and ans["deviation"]["name"] == "always"
        behavior = mon.request("GET_BEHAVIOR")
        assert behavior["deviation"] == ans["deviation"] and behavior["samples"] == len(behavior["trace"]) > 0


def test_the_trace_and_the_monitors_resets_go_in_one_exchange(served):
    """After a stopped move the supervisor needs the trace and the monitor reset: both go in
    one round trip, answered as if sent one at a time, in order; a refused one in its place."""
    with _link(served.endpoint) as link:
        fs, mon, ans = _stopped_move(link)
        assert ans["status"] == "interrupted"
        before = link.exchanges
        got = link.request_many("low_level_monitor", [("GET_BEHAVIOR", {}), ("MONITOR_PROFILE", {"name": "no-such"}),
                                                      ("STOP_EVALUATION", {"name": "always"})])
        assert link.exchanges - before == 1
        assert got[0] == mon.request("GET_BEHAVIOR") and got[0]["deviation"]["name"] == "always"
        assert isinstance(got[1], KeyError) and "no-such" in str(got[1])
        # the request behind the refused one went: the condition no longer stops a move
        assert fs.call("scara_1", "move_wc", 0.35, 0.05, 0.38, 0.0)["status"] != "interrupted"


def test_sensor_sweep_is_one_read_with_the_values_of_single_reads(served):
    from engine.supervisor.frameport import SENSOR_SLOTS, FramePort
    from engine.supervisor.frameport import slot_text as _text

    with _link(served.endpoint) as link:
        fs = load_cell_model(request_timeout=2.0)
        link.bind(fs)
        port = FramePort(fs)
        link.simulation({"op": "set", "name": "tool_on_wrist", "value": "gripper-2"})
        one_by_one = {}
        for name, (frame, slot) in SENSOR_SLOTS.items():
            if name == "gripper-state":
                continue
            one_by_one[name] = _text(fs.get(frame, slot))
        one_by_one["gripper-state"] = _text(fs.get(_frame_of(one_by_one["tool-attached"]), "gripper_state"))
        before = link.exchanges
        first = port.sensors()
        # the ten sensors and the controller's health in one exchange (a Read, and the health's
        # call right behind it); the wrist's tool was not the one the port knew: its gripper
        # state read once more, from the new tool
        assert link.exchanges - before == 2 and first["gripper-state"] == one_by_one["gripper-state"]
        before = link.exchanges
        swept = port.sensors()
        assert link.exchanges - before == 1
        assert swept.pop("controller") == "ok"
        assert swept == one_by_one
        assert swept["tool-attached"] == "gripper-2" and port.tool_frame == "gripper_2"
        # read_slots on its own: the answers of the single reads, in order
        answers = link.read_slots([("operational_server", "@READ", {"_slot": "feeder_1.part_present"}),
                                   ("operational_server", "@READ", {"_slot": "fixture_1.jig_present"})])
        assert [a["value"] for a in answers] == [fs.get("feeder_1", "part_present"), fs.get("fixture_1", "jig_present")]


def _frame_of(tool):
    return str(tool).replace("-", "_")


def test_cell_show_browses_through_the_mapping_and_reports_what_is_missing(served, tmp_path):
    ok = _cli("cell", "show", "--cell", served.endpoint, "--insecure", "--pki", str(tmp_path / "c"), "--json")
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["missing"] == []
    text = (ROOT / "kb" / "cell" / "blearn-opcua.yaml").read_text()
    bad = tmp_path / "mine.yaml"
    bad.write_text(text.replace("blearn-sim:", "mine:").replace("{read: feeder_2.part_present}",
                                                                "{read: feeder_2.part_here}"))
    out = _cli("cell", "show", "--cell", served.endpoint, "--insecure", "--pki", str(tmp_path / "c"),
               "--mapping", str(bad))
    assert out.returncode == 0, out.stderr
    assert "1 missing" in out.stdout and "feeder_2.part_present -> feeder_2.part_here" in out.stdout


# -- security --------------------------------------------------------------------------------------

def test_serve_prints_endpoint_and_certificate_fingerprint(secure):
    text = "".join(secure.banner)
    assert secure.endpoint in text
    fp = (secure.pki / "server-cert.der").read_bytes()
    from cell.opcua.security import fingerprint

    assert fingerprint(fp) in text and "None" not in text.split("security:")[1].split(";")[0]


def test_password_login_over_sign_and_encrypt(secure, tmp_path):
    with OpcuaLink(secure.endpoint, credentials=Credentials(user="op", password=PASSWORD), pki=tmp_path) as link:
        fs = load_cell_model()
        link.bind(fs)
        assert fs.get("tool_magazine_1", "tool_on_wrist") == "gripper-1"
        assert link.client.security_policy.Mode.name == "SignAndEncrypt"
    assert (tmp_path / "client-cert.der").exists()   # created on first use, in the folder named


@pytest.mark.parametrize("creds, why", [
    (Credentials(insecure=True), "security mode None"),
    (Credentials(user="op", password="wrong"), "BadUserAccessDenied"),
    (Credentials(user="intruder", password=PASSWORD), "BadUserAccessDenied"),
    (Credentials(certificate=True), "BadUserAccessDenied"),    # a certificate the server does not trust
])
def test_secure_server_refuses(secure, tmp_path, creds, why):
    with pytest.raises(OpcuaInputError) as e:
        OpcuaLink(secure.endpoint, credentials=creds, pki=tmp_path / "untrusted").connect()
    assert e.value.code == "UA104" and why in str(e.value)


def test_certificate_login_once_trusted(secure, tmp_path):
    link = OpcuaLink(secure.endpoint, credentials=Credentials(certificate=True), pki=tmp_path)
    with pytest.raises(OpcuaInputError):
        link.connect()
    shutil.copy(tmp_path / "client-cert.der", secure.pki / "trusted" / "supervisor.der")
    with OpcuaLink(secure.endpoint, credentials=Credentials(certificate=True), pki=tmp_path) as link:
        fs = load_cell_model()
        link.bind(fs)
        assert fs.get("fixture_1", "jig_present") is True


@pytest.mark.slow
def test_a_server_with_another_certificate_is_refused(pki, tmp_path):
    # trust on first use: the client keeps the first certificate a server showed at an
    # endpoint and refuses a different one there later (another server, or an impostor)
    first = Served(pki / "first", insecure=False)
    port = first.port
    try:
        with OpcuaLink(first.endpoint, credentials=Credentials(user="op", password=PASSWORD), pki=tmp_path):
            pass
    finally:
        first.stop()
    other = Served(pki / "other", insecure=False, port=port)
    try:
        with pytest.raises(OpcuaInputError) as e:
            OpcuaLink(other.endpoint, credentials=Credentials(user="op", password=PASSWORD), pki=tmp_path).connect()
    finally:
        other.stop()
    assert e.value.code == "UA107" and "another certificate" in str(e.value)


def test_cli_refuses_without_credentials_and_insecure_off_loopback(tmp_path):
    out = _cli("cell", "show", "--cell", "opc.tcp://127.0.0.1:1/cellsup", "--pki", str(tmp_path),
               env={"CELLSUP_OPCUA_PASSWORD": ""})
    assert out.returncode == 1 and "[UA103]" in out.stderr and "Traceback" not in out.stderr
    out = _cli("run", PLAN, "--cell", "opc.tcp://192.0.2.7:4840/cellsup", "--insecure")
    assert out.returncode == 1 and "[UA102]" in out.stderr
    out = _cli("cell", "serve", "--endpoint", "opc.tcp://0.0.0.0:4840/cellsup", "--insecure")
    assert out.returncode == 1 and "[UA102]" in out.stderr
    out = _cli("run", PLAN, "--cell", "http://127.0.0.1/x", "--insecure")
    assert out.returncode == 1 and "[UA101]" in out.stderr


# -- faults ------------------------------------------------------------------------------------------

def test_server_not_answering_is_controller_not_answering(served):
    with _link(served.endpoint, read_timeout=0.5) as link:
        fs = load_cell_model()
        link.bind(fs)
        link.simulation({"op": "hang", "seconds": 3.0})   # longer than the 2 s request timeout
        with pytest.raises(ControllerTimeout) as e:
            fs.get("feeder_1", "part_present")
        assert e.value.fault == "controller-not-answering"
        # once it answers again, the same link goes on
        threading.Event().wait(1.5)   # (the failed read waited the other 2 s)
        assert fs.get("feeder_1", "part_present") in (True, False)


def test_dropped_subscription_is_connection_lost_then_recovers(served):
    with _link(served.endpoint, deviation_timeout=0.5) as link:
        fs = load_cell_model()
        link.bind(fs)
        mon = fs.server("low_level_monitor")
        mon.request("DEFINE_CONDITION", name="always", channel="force", op=">", threshold=-1.0)
        link.simulation({"op": "drop-subscriptions"})
        mon.request("START_EVALUATION", name="always")
        with pytest.raises(ConnectionLost) as e:
            fs.call("scara_1", "move_wc", 0.35, 0.05, 0.38, 0.0)
        assert e.value.fault == "connection-lost" and "subscription" in str(e.value)
        # the next request reconnects and subscribes again
        ans = fs.call("scara_1", "move_wc", 0.35, 0.1, 0.38, 0.0)
        mon.request("STOP_EVALUATION", name="always")
        assert ans["status"] == "interrupted" and link.reconnects >= 1


def test_session_timeout_is_connection_lost_then_reconnects(served):
    with _link(served.endpoint) as link:
        fs = load_cell_model()
        link.bind(fs)
        assert fs.get("feeder_1", "part_present") in (True, False)
        # the server closes every session, as it does with one that timed out
        link.simulation({"op": "expire-sessions"})
        threading.Event().wait(0.6)
        with pytest.raises(ConnectionLost) as e:
            fs.get("feeder_1", "part_present")
        assert e.value.fault == "connection-lost"
        assert fs.get("feeder_1", "part_present") in (True, False)   # reconnected
        assert link.reconnects == 1


def test_server_killed_mid_move_is_a_system_fault_and_the_journal_keeps_everything(pki, tmp_path):
    from engine.clips import Engine
    from engine.journal import Journal
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.supervisor.harness import SimHarness
    from engine.supervisor.remote import RemoteCell
    from kb.loader import load_kb

    server = Served(pki / "killed", insecure=True, users=())
    try:
        link = OpcuaLink(server.endpoint, credentials=Credentials(insecure=True), pki=tmp_path, reconnect_tries=2,
                         backoff=(0.05, 0.1), read_timeout=1.0, connect_timeout=2.0)
        link.connect()
        kb = load_kb()
        plan = load_plan(PLAN, kb=kb)
        harness = SimHarness(seed=0, remote=RemoteCell(link))
        harness.reset(plan)
        killed = []

        def before(node, attempt):
            harness.before_node(node, attempt)
            if node.operator == "transfer" and not killed:
                # the server process dies while the transfer move is on its way
                t = threading.Timer(0.03, server.kill)
                t.start()
                killed.append(t)

        with Journal(tmp_path / "j.db") as journal:
            sup = Supervisor(kb, Engine(kb), journal=journal, port=harness.new_port(plan), before_node=before)
            report = sup.run_plan(plan)
        killed[0].join()
    finally:
        server.stop()
        link.close()
    assert report.status == "escalated"
    db = sqlite3.connect(tmp_path / "j.db")
    failures = [r[0] for r in db.execute("SELECT failure FROM diagnoses")]
    assert failures and all("collision" not in f for f in failures)
    assert any(f in ("connection-lost", "controller-not-answering", "communication-fault", "system-fault")
               for f in failures), failures
    kinds = [r[0] for r in db.execute("SELECT kind FROM events ORDER BY id")]
    assert kinds[0] == "run-started" and kinds[-1] == "run-finished"
    # everything dispatched before the kill is in the journal
    dispatched = [r[0] for r in db.execute("SELECT node FROM events WHERE kind='node-dispatched'")]
    plan_nodes = {n.id: n.operator for n in plan.walk()}
    assert "transfer" in [plan_nodes.get(n) for n in dispatched]


def test_same_journal_with_a_simulated_controller_fault(served, tmp_path):
    # a fault of the simulated controller travels as a Bad status and comes out as the same
    # fault, with the same message, as in process
    common = [PLAN, "--seed", "1", "--nominal-runs", "0", "--fault", "controller-not-answering@grasp",
              "--operator", ANSWERS]
    local = _cli("run", *common, "--journal", str(tmp_path / "local.db"))
    remote = _cli("run", *common, "--journal", str(tmp_path / "remote.db"), "--cell", served.endpoint, "--insecure",
                  "--pki", str(tmp_path / "client"))
    assert local.returncode == 0 and remote.returncode == 0, remote.stderr
    a, b = _journal(tmp_path / "local.db"), _journal(tmp_path / "remote.db")
    assert any("controller-not-answering" in str(row) for row in a["diagnoses"])
    assert a == b


def test_a_server_without_the_control_object_is_a_real_cell(tmp_path):
    # a plain OPC UA server (no simulation object): supervised as a real cell, so the
    # simulation's provocations are refused before anything runs
    import asyncio

    from asyncua import Server

    from .opcua_helpers import free_port

    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/plain"
    started, stop = threading.Event(), threading.Event()

    def run_server():
        async def main():
            srv = Server()
            await srv.init()
            srv.set_endpoint(endpoint)
            async with srv:
                started.set()
                while not stop.is_set():
                    await asyncio.sleep(0.05)
        asyncio.run(main())

    t = threading.Thread(target=run_server, daemon=True)
    t.start()
    try:
        assert started.wait(30)
        with _link(endpoint, pki=tmp_path) as link:
            assert link.has_simulation() is False
        out = _cli("run", PLAN, "--cell", endpoint, "--insecure", "--pki", str(tmp_path), "--provoke",
                   "object-still@transfer", "--nominal-runs", "0")
        assert out.returncode == 1 and "[UA106]" in out.stderr and "Traceback" not in out.stderr
        # a campaign and training episodes need the simulation too: refused, nothing written
        for cmd in (["campaign", "--runs", "1", "--nominal-runs", "2", "--out", str(tmp_path / "camp")],
                    ["train", "approach-ungrasp", "--episodes", "1", "--store", str(tmp_path / "s.db")]):
            out = _cli(*cmd, "--cell", endpoint, "--insecure", "--pki", str(tmp_path))
            assert out.returncode == 1 and "[UA106]" in out.stderr and "cellsup cell serve" in out.stderr, cmd
            assert "Traceback" not in out.stderr
        assert not (tmp_path / "camp").exists() and not (tmp_path / "s.db").exists()
    finally:
        stop.set()
        t.join(10)
