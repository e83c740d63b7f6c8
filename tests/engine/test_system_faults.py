"""Faults in the cell: ``cellsup run PLAN --fault KIND`` for each system fault
the simulated cell can inject.

For each kind the supervisor must: finish within a bounded time (the child
process has a timeout: every wait inside has one too), not call it a
collision, classify it as the right system-fault node of the taxonomy,
explain it (``cellsup explain --event``), escalate or stop instead of carrying
on, and leave the whole story in the journal (run started, nodes dispatched,
the failure, its diagnosis, the escalation, run finished).

The runs use ``--nominal-runs 0`` (no learned bands): the faults are seen by
the signal-health checks and the discrete sensors, which is what keeps a
sensor fault from being read as a collision.
"""
from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from engine.cli import main
from kb.loader import load_kb

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"
ENV = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
RUN_TIMEOUT = 120  # s; a run that has not finished by then is hung

#: injected fault kind -> the taxonomy node the supervisor must name
FAULTS = {
    "controller-not-answering": "controller-not-answering",
    "controller-late": "controller-late",
    "connection-lost": "connection-lost",
    "ft-dropout": "ft-dropout",
    "ft-frozen": "ft-frozen",
    "ft-saturated": "ft-saturated",
    "ft-nan": "ft-nan",
    "sensor-stuck": "discrete-sensor-stuck",
    "gripper-not-closing": "gripper-does-not-close",
}
# controller-late and sensor-stuck were fixed in the supervisor (signal-health deviations of a
# primitive are a system fault; a default stuck sensor, found by the feeder's contradicting answer).
KNOWN_BUGS: dict[str, str] = {}


def _param(kind):
    marks = [pytest.mark.xfail(strict=True, reason=KNOWN_BUGS[kind])] if kind in KNOWN_BUGS else []
    return pytest.param(kind, marks=marks, id=kind)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """One ``cellsup run --fault KIND --json`` per kind, one after the other (in
    parallel on a loaded machine the simulated controller's wall-clock timeout
    would trip and turn every fault into 'not answering')."""
    out = {}
    for kind in FAULTS:
        work = tmp_path_factory.mktemp(kind)
        journal = work / "journal.db"
        t0 = time.monotonic()
        try:
            res = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--fault", kind,
                                  "--nominal-runs", "0", "--journal", str(journal), "--json"],
                                 capture_output=True, text=True, timeout=RUN_TIMEOUT, cwd=work, env=ENV)
        except subprocess.TimeoutExpired:
            res = None
        out[kind] = (res, journal, time.monotonic() - t0)
    return out


def _report(runs, kind) -> tuple[dict, Path]:
    res, journal, seconds = runs[kind]
    assert res is not None, f"cellsup run --fault {kind} did not finish in {RUN_TIMEOUT} s"
    assert "Traceback" not in res.stderr, res.stderr[-2000:]
    assert res.returncode == 0, res.stderr[-2000:]
    return json.loads(res.stdout), journal


@pytest.mark.parametrize("kind", [_param(k) for k in FAULTS])
def test_fault_is_classified_as_the_right_system_fault(kind, runs):
    report, _ = _report(runs, kind)
    kb = load_kb()
    assert report["failures"], f"--fault {kind}: the run saw no failure (status {report['status']})"
    named = report["failures"][0]["failure"]
    assert named == FAULTS[kind]
    assert kb.taxonomy.is_a(named, "system-fault")


@pytest.mark.parametrize("kind", [_param(k) for k in FAULTS])
def test_fault_stops_or_escalates_safely(kind, runs):
    report, _ = _report(runs, kind)
    # a system fault has no recovery strategy of the plan's: the run must not
    # claim success, and the top of the plan asks for a replan
    assert report["status"] in ("escalated", "stopped", "failed"), report["status"]
    assert report["failures"][0]["outcome"] == "escalated"


@pytest.mark.parametrize("kind", [_param(k) for k in FAULTS])
def test_fault_is_never_called_a_collision(kind, runs):
    _, journal = _report(runs, kind)
    kb = load_kb()
    with sqlite3.connect(journal) as conn:
        named = [r[0] for r in conn.execute("SELECT failure FROM diagnoses")]
    assert named, "no diagnosis in the journal"
    assert not [n for n in named if kb.taxonomy.is_a(n, "collision")], named


@pytest.mark.parametrize("kind", [_param(k) for k in FAULTS])
def test_journal_keeps_the_whole_story(kind, runs):
    report, journal = _report(runs, kind)
    with sqlite3.connect(journal) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        events = conn.execute("SELECT id, kind, node, run FROM events ORDER BY id").fetchall()
        (status,) = conn.execute("SELECT status FROM runs").fetchone()
    kinds = [e[1] for e in events]
    assert kinds[0] == "run-started" and kinds[-1] == "run-finished"
    for needed in ("node-dispatched", "failure", "diagnosis", "escalated"):
        assert needed in kinds, f"no {needed} event: {kinds}"
    assert kinds.index("node-dispatched") < kinds.index("failure") < kinds.index("diagnosis")
    failure_node = events[kinds.index("failure")][2]
    assert failure_node in {e[2] for e in events if e[1] == "node-dispatched"}
    assert status == report["status"]
    assert [e[0] for e in events] == list(range(events[0][0], events[0][0] + len(events)))  # nothing lost


@pytest.mark.parametrize("kind", [_param(k) for k in FAULTS])
def test_fault_is_explained(kind, runs, capsys):
    report, journal = _report(runs, kind)
    event = report["failures"][0]["event"]
    capsys.readouterr()
    assert main(["explain", "--event", str(event), "--journal", str(journal)]) == 0
    text = capsys.readouterr().out
    assert FAULTS[kind] in text
    assert "system fault" in text
    assert "collision" not in text.replace("collision-", "")  # 'collision' only as part of another name


def test_every_fault_kind_of_the_cell_is_covered():
    from engine.supervisor.harness import SimHarness

    assert set(SimHarness.fault_kinds()) == set(FAULTS)


DEMO_KINDS = [
    pytest.param("connection-lost", id="connection-lost"),
    # fixed in the demo: a gripper fault is injected at the grasp, where the gripper closes
    pytest.param("gripper-not-closing", id="gripper-not-closing"),
]


@pytest.mark.slow
@pytest.mark.parametrize("kind", DEMO_KINDS)
def test_demo_with_another_fault_calls_it_by_its_name(kind, tmp_path):
    """``cellsup demo --fault KIND``: the demo's own test covers its default
    (ft-dropout); these a link fault and a gripper fault (the kind most easily
    mistaken for a lost part)."""
    out = tmp_path / "demo"
    res = subprocess.run([sys.executable, "-m", "engine", "demo", "--fault", kind, "--episodes", "6",
                          "--nominal-runs", "3", "--out", str(out)], capture_output=True, text=True,
                         timeout=RUN_TIMEOUT * 2, cwd=tmp_path, env=ENV)
    assert res.returncode == 0 and "Traceback" not in res.stderr, res.stderr[-3000:]
    report = json.loads((out / "report.json").read_text())
    fault = [f for f in report["failures"] if "system fault" in f["scenario"]]
    assert fault, [f["scenario"] for f in report["failures"]]
    last = fault[-1]
    assert last["failure"] == FAULTS[kind] and last["family"] == "system-fault"
    assert last["outcome"] == "escalated"
    assert not any("collision" in c for c in last["classification"])
    kb = load_kb()
    with sqlite3.connect(out / "journal.db") as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        (run_id,) = conn.execute("SELECT run FROM events WHERE id = ?", (last["event"],)).fetchone()
        named = [r[0] for r in conn.execute("SELECT failure FROM diagnoses WHERE run = ?", (run_id,))]
    assert named and not [n for n in named if kb.taxonomy.is_a(n, "collision")], named
