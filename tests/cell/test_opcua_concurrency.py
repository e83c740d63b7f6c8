"""A concurrent stage over OPC UA: the transfer and the feed beside it, with the transfer failing,
give the same journal in process and through a `cellsup cell serve` process on 127.0.0.1."""
from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys

import pytest

from .opcua_helpers import ROOT, Served

pytestmark = pytest.mark.slow

PLAN = str(ROOT / "examples" / "plans" / "pick-and-place.yaml")
ANSWERS = str(ROOT / "examples" / "operator-answers.yaml")


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    s = Served(tmp_path_factory.mktemp("pki") / "server", insecure=True)
    yield s
    s.stop()


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "engine", *args], cwd=ROOT, env=dict(os.environ),
                          capture_output=True, text=True, timeout=300)


def _events(path):
    db = sqlite3.connect(path)
    rows = db.execute("SELECT kind, node, episode, data FROM events ORDER BY id").fetchall()
    db.close()
    return [(k, n, e, json.loads(d)) for k, n, e, d in rows]


def test_a_failing_branch_beside_a_feed_gives_the_same_journal_over_opcua(served, tmp_path):
    common = [PLAN, "--seed", "3", "--nominal-runs", "3", "--provoke", "object-still@transfer",
              "--operator", ANSWERS, "--json"]
    local = _cli("run", *common, "--journal", str(tmp_path / "local.db"))
    assert local.returncode == 0, local.stderr
    remote = _cli("run", *common, "--journal", str(tmp_path / "remote.db"), "--cell", served.endpoint,
                  "--insecure", "--pki", str(tmp_path / "client"))
    assert remote.returncode == 0, remote.stderr
    a, b = _events(tmp_path / "local.db"), _events(tmp_path / "remote.db")
    assert a == b
    started = [e for e in a if e[0] == "branch-started"]
    assert {e[1] for e in started} == {"transfer", "feed-next-part"}
    assert len({e[3]["sim_t"] for e in started[:2]}) == 1      # started at the same simulated time
    assert any(e[0] in ("branch-decision", "branch-finished") for e in a), [e[0] for e in a]
