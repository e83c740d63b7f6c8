"""The journal survives a hard kill of ``cellsup run``.

A reader in the test process watches the journal while the supervisor writes
it (WAL: readers see committed events only) and remembers the last event id it
saw; the run is SIGKILLed a random moment after its first event. Afterwards
the journal must pass ``PRAGMA integrity_check``, open with
:class:`engine.journal.Journal`, still hold every event the reader saw, with
no gap, and ``cellsup explain --event`` must answer for each failure recorded.
``bench/bench_reliability.py`` repeats this 20+ times.
"""
from __future__ import annotations

import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from engine.cli import main
from engine.journal import Journal

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"
ENV = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")


def _max_event(journal: Path) -> int:
    try:
        conn = sqlite3.connect(f"file:{journal}?mode=ro", uri=True, timeout=0.2)
        try:
            row = conn.execute("SELECT MAX(id) FROM events").fetchone()
        finally:
            conn.close()
    except sqlite3.Error:  # not created yet, or the schema not committed yet
        return 0
    return int(row[0] or 0)


def kill_run_after_first_event(journal: Path, extra: float, *, timeout: float = 60) -> int:
    """Run the supervisor with two provoked failures, SIGKILL it ``extra`` s after
    its first journal event; the highest event id a reader saw committed."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "engine", "run", str(PLAN), "--journal", str(journal),
         "--provoke", "object@approach-ungrasp", "--provoke", "slippage@transfer", "--json"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=journal.parent, env=ENV)
    seen = 0
    stop = threading.Event()

    def watch():
        nonlocal seen
        while not stop.is_set():
            seen = max(seen, _max_event(journal))
            time.sleep(0.01)

    watcher = threading.Thread(target=watch)
    watcher.start()
    try:
        deadline = time.monotonic() + timeout
        while seen == 0 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(extra)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        stop.set()
        watcher.join()
    return seen


def check_journal_after_kill(journal: Path, seen: int, capsys=None) -> int:
    """The checks of the module docstring; returns the number of events kept."""
    with sqlite3.connect(journal) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        ids = [r[0] for r in conn.execute("SELECT id FROM events ORDER BY id")]
        datas = [r[0] for r in conn.execute("SELECT data FROM events ORDER BY id")]
    assert ids == list(range(1, len(ids) + 1)), "a gap in the event ids"
    assert len(ids) >= seen, f"the reader saw event {seen}, the journal has {len(ids)}"
    for d in datas:
        json.loads(d or "{}")
    with Journal(journal) as j:
        events = j.events()
    assert len(events) == len(ids)
    if capsys is not None:
        failures = [e for e in events if e.get("kind") == "failure"]
        for e in failures:
            capsys.readouterr()
            assert main(["explain", "--event", str(e["id"]), "--journal", str(journal)]) == 0
            assert capsys.readouterr().out
    return len(ids)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_run_killed_mid_journal_keeps_every_committed_event(seed, tmp_path, capsys):
    journal = tmp_path / "journal.db"
    seen = kill_run_after_first_event(journal, random.Random(seed).uniform(0.05, 0.6))
    assert seen > 0, "the run never wrote an event"
    check_journal_after_kill(journal, seen, capsys)


def test_journal_checker_can_fail(tmp_path):
    journal = tmp_path / "journal.db"
    with Journal(journal) as j:
        run = j.start_run("p", seed=0)
        for _ in range(5):
            j.record("node-dispatched", run=run, node="a")
    with pytest.raises(AssertionError):
        check_journal_after_kill(journal, seen=9)
    with sqlite3.connect(journal) as conn:
        conn.execute("DELETE FROM events WHERE id = 3")
    with pytest.raises(AssertionError):
        check_journal_after_kill(journal, seen=2)
