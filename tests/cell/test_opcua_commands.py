"""`cellsup campaign`, `cellsup train` and `cellsup demo` with `--cell`: the same results over a
served simulated cell (`cellsup cell serve` on 127.0.0.1) as in process.

One server for the module, stopped by its fixture; every command is bounded by a timeout.
"""
from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys

import pytest

from .opcua_helpers import ROOT, Served

pytestmark = pytest.mark.slow

MIX = """\
nominal: 0.0
per_run: 1
provoke:
  - {kind: object-still, nodes: [approach-ungrasp]}
  - {kind: slippage, nodes: [transfer]}
"""


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    s = Served(tmp_path_factory.mktemp("pki") / "server", insecure=True)
    yield s
    s.stop()


def _cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "engine", *args], cwd=ROOT, env=dict(os.environ),
                          capture_output=True, text=True, timeout=timeout)


def _both(served, tmp_path, args, local_out, remote_out):
    """The command in process and over ``--cell`` (each with its own output argument)."""
    local = _cli(*args, *local_out)
    assert local.returncode == 0, local.stderr
    remote = _cli(*args, *remote_out, "--cell", served.endpoint, "--insecure", "--pki", str(tmp_path / "client"))
    assert remote.returncode == 0, remote.stderr
    return local, remote


def _rows(path, skip=("time", "started", "finished", "created")):
    """Every row of every table, without wall-clock columns."""
    db = sqlite3.connect(path)
    out = {}
    for (table,) in db.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"):
        cols = [r[1] for r in db.execute(f"PRAGMA table_info({table})") if r[1] not in skip]
        out[table] = db.execute(f"SELECT {', '.join(cols)} FROM {table} ORDER BY rowid").fetchall()
    db.close()
    return out


def test_campaign_over_opcua_gives_the_same_report_and_truth(served, tmp_path):
    mix = tmp_path / "mix.yaml"
    mix.write_text(MIX, encoding="utf-8")
    common = ["campaign", "--runs", "2", "--seed", "11", "--nominal-runs", "4", "--band-k", "8", "--mix", str(mix),
              "--json"]
    _both(served, tmp_path, common, ["--out", str(tmp_path / "local")], ["--out", str(tmp_path / "remote")])
    a = json.loads((tmp_path / "local" / "report.json").read_text(encoding="utf-8"))
    b = json.loads((tmp_path / "remote" / "report.json").read_text(encoding="utf-8"))
    assert a == b
    ja, jb = _rows(tmp_path / "local" / "journal.db"), _rows(tmp_path / "remote" / "journal.db")
    # the truth of every node run was labelled over OPC UA too, with the provoked failures in it
    db = sqlite3.connect(tmp_path / "remote" / "journal.db")
    assert db.execute("SELECT count(*) FROM truth WHERE failure=1 AND event IS NOT NULL").fetchone()[0] >= 1
    db.close()
    assert ja == jb


def test_train_over_opcua_stores_the_same_examples(served, tmp_path):
    common = ["train", "approach-ungrasp", "--episodes", "3", "--seed", "4", "--provoke", "object", "slippage",
              "--json"]
    local, remote = _both(served, tmp_path, common, ["--store", str(tmp_path / "local.db")],
                          ["--store", str(tmp_path / "remote.db")])
    sa, sb = json.loads(local.stdout), json.loads(remote.stdout)
    assert sa["classes"] == sb["classes"] and sa["provoked"] == sb["provoked"]
    ra, rb = _rows(tmp_path / "local.db"), _rows(tmp_path / "remote.db")
    assert any(ra.values()) and ra == rb


def test_train_with_gui_and_cell_is_refused(tmp_path):
    out = _cli("train", "transfer", "--episodes", "1", "--store", str(tmp_path / "s.db"), "--gui", "--cell",
               "opc.tcp://127.0.0.1:4999/none", "--insecure", timeout=120)
    assert out.returncode == 1 and "[CT107]" in out.stderr and "Traceback" not in out.stderr
    assert not (tmp_path / "s.db").exists()


def test_campaign_input_is_checked_before_connecting(tmp_path):
    # nothing listens there: a bad count is reported, not the missing server
    out = _cli("campaign", "--runs", "0", "--out", str(tmp_path / "c"), "--cell", "opc.tcp://127.0.0.1:4999/none",
               "--insecure", timeout=120)
    assert out.returncode == 1 and "[CP120]" in out.stderr and "Traceback" not in out.stderr


def _plain(report, out):
    """The demo's report without its wall times, and with its output folder named OUT."""
    text = json.dumps({k: v for k, v in report.items() if k != "timings"}, sort_keys=True).replace(str(out), "OUT")

    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in ("seconds", "wall_s", "duration_s")}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x
    return strip(json.loads(text))


def test_demo_over_opcua_gives_the_same_report(served, tmp_path):
    common = ["demo", "--quick", "--seed", "2", "--campaign-runs", "2"]
    _both(served, tmp_path, common, ["--out", str(tmp_path / "local")], ["--out", str(tmp_path / "remote")])
    a = _plain(json.loads((tmp_path / "local" / "report.json").read_text(encoding="utf-8")), tmp_path / "local")
    b = _plain(json.loads((tmp_path / "remote" / "report.json").read_text(encoding="utf-8")), tmp_path / "remote")
    assert a["runs"] and a["failures"] and a == b
    # the truth of the demo's campaign was labelled over OPC UA as in process
    ja, jb = (_rows(tmp_path / side / "campaign" / "journal.db") for side in ("local", "remote"))
    assert jb["truth"] and ja["truth"] == jb["truth"]
