"""No lost training data: the example store survives a hard kill of
``cellsup train``, two writers at once, and files of older or damaged schemas.

The kill test starts the real command in a child process and SIGKILLs it at a
random moment. ``cellsup train`` prints ``episodes: N/TOTAL`` on stderr after
each example is committed, so N is what it *reported as stored*; the store
must then pass ``PRAGMA integrity_check``, be readable by ``cellsup dataset
info``, hold every reported example, and at most the one in flight more
(committed, killed before it could say so). ``bench/bench_reliability.py``
repeats the kill 20+ times.
"""
from __future__ import annotations

import json
import os
import random
import re
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from learning.errors import DataError
from learning.store import SCHEMA_VERSION, Example, ExampleStore

ENV = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
PROGRESS = re.compile(r"episodes: (?P<log>\d+)/\d+|(?P<bar>\d+)/\d+ episodes")  # a log's line, a terminal's bar


def _cellsup(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True,
                          timeout=120, cwd=cwd, env=ENV)


def kill_train_at(db: Path, delay: float, episodes: int = 400, seed: int = 0, after_first: bool = False) -> int:
    """Start ``cellsup train`` on ``db``, SIGKILL it ``delay`` s later; the number
    of examples it reported as stored.

    ``after_first``: count ``delay`` from its first stored example instead of
    from its start, so that the kill surely lands while it writes (on a loaded
    machine the start alone can take longer than ``delay``)."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "engine", "train", "approach-ungrasp", "--episodes", str(episodes),
         "--seed", str(seed), "--store", str(db)],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=db.parent, env=ENV)
    chunks: list[bytes] = []
    first = threading.Event()

    def read() -> None:
        for chunk in iter(lambda: proc.stderr.read1(4096), b""):
            chunks.append(chunk)
            if PROGRESS.search(b"".join(chunks).decode("utf-8", "replace")):
                first.set()
        first.set()  # ended (or died) before storing anything

    reader = threading.Thread(target=read)
    reader.start()
    if after_first:
        first.wait(timeout=120)
    time.sleep(delay)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    reader.join(timeout=30)  # the pipe holds whatever it printed before it died
    text = b"".join(chunks).decode("utf-8", "replace")
    assert "Traceback" not in text, text
    done = [int(m.group("log") or m.group("bar")) for m in PROGRESS.finditer(text)]
    return max(done, default=0)


def check_store_after_kill(db: Path, reported: int, before: int = 0) -> int:
    """The checks of the module docstring; returns the number of examples found."""
    if not db.exists():
        assert reported == 0
        return 0
    with sqlite3.connect(db) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    res = _cellsup("dataset", "info", str(db), "--json", cwd=db.parent)
    if res.returncode == 1 and reported == 0 and before == 0:
        # killed while creating the file: the schema is written in one transaction,
        # so the file is either a store or an empty database, never half a schema
        assert "[LD201]" in res.stderr and "Traceback" not in res.stderr
        return 0
    assert res.returncode == 0, res.stderr
    info = json.loads(res.stdout)
    assert info["schema_version"] == SCHEMA_VERSION
    n = info["n_examples"] - before
    assert reported <= n <= reported + 1, f"reported {reported}, found {n}"
    with ExampleStore(db, create=False) as store:
        rows = store.examples()[before:]
    assert [r.meta["episode"] for r in rows] == list(range(n))  # no gap, no duplicate
    assert all(r.window.shape == (15, 6) and np.isfinite(r.window).all() for r in rows)
    return n


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.slow
def test_train_killed_at_a_random_moment_loses_nothing_it_reported(seed, tmp_path):
    rng = random.Random(seed)
    db = tmp_path / "store.db"
    reported = kill_train_at(db, rng.uniform(0.0, 1.0), seed=seed, after_first=True)
    assert 1 <= reported < 400, "the kill must land while training writes, or the test proves nothing"
    n = check_store_after_kill(db, reported)
    # the store stays usable: a second run appends after the kill
    res = _cellsup("train", "approach-ungrasp", "--episodes", "3", "--store", str(db), "--json", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    with ExampleStore(db, create=False) as store:
        assert len(store) == n + 3


def test_kill_checks_can_fail(tmp_path):
    """The checker notices a lost example (so the kill test is not vacuous)."""
    db = tmp_path / "store.db"
    with ExampleStore(db) as store:
        for i in range(4):
            store.add(Example("approach-ungrasp", "normal", {}, np.zeros((15, 6)), meta={"episode": i}))
    with pytest.raises(AssertionError):
        check_store_after_kill(db, reported=6)
    with sqlite3.connect(db) as conn:
        conn.execute("DELETE FROM examples WHERE id = 2")
    with pytest.raises(AssertionError):
        check_store_after_kill(db, reported=3)


WRITER = """
import sys, numpy as np
from learning.store import Example, ExampleStore
name, n = sys.argv[1], int(sys.argv[2])
with ExampleStore(sys.argv[3]) as store:
    for i in range(n):
        store.add(Example("approach-ungrasp", "normal", {"writer": name}, np.full((15, 6), float(i)),
                          meta={"writer": name, "i": i}))
"""


def test_two_processes_appending_at_once_lose_nothing(tmp_path):
    db = tmp_path / "store.db"
    with ExampleStore(db):
        pass  # both writers open an existing store (creating it is a one-off)
    n = 150
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, name, str(n), str(db)], env=ENV,
                              stderr=subprocess.PIPE, text=True) for name in ("a", "b")]
    for p in procs:
        _, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    with ExampleStore(db, create=False) as store:
        rows = store.examples()
    assert len(rows) == 2 * n
    for name in ("a", "b"):
        mine = [r for r in rows if r.meta["writer"] == name]
        assert [r.meta["i"] for r in mine] == list(range(n))
        assert all(float(r.window[0, 0]) == r.meta["i"] for r in mine)
    assert len({r.id for r in rows}) == 2 * n


@pytest.mark.slow
def test_two_train_commands_into_one_store(tmp_path):
    db = tmp_path / "store.db"
    cmd = [sys.executable, "-m", "engine", "train", "approach-ungrasp", "--episodes", "25", "--store", str(db),
           "--json"]
    procs = [subprocess.Popen(cmd + ["--seed", str(s)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, cwd=tmp_path, env=ENV) for s in (1, 2)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    with ExampleStore(db, create=False) as store:
        rows = store.examples()
    assert len(rows) == 50
    assert sorted(r.meta["episode"] for r in rows) == sorted(list(range(25)) * 2)
    with sqlite3.connect(db) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert conn.execute("PRAGMA journal_mode").fetchone() == ("wal",)


V1 = """
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
CREATE TABLE examples (id INTEGER PRIMARY KEY AUTOINCREMENT, operation TEXT NOT NULL,
                       label TEXT NOT NULL, window BLOB NOT NULL, created TEXT NOT NULL);
"""


def _v1_store(path: Path, windows: list[bytes]) -> None:
    with sqlite3.connect(path) as conn:
        conn.executescript(V1)
        for i, w in enumerate(windows):
            conn.execute("INSERT INTO examples(operation, label, window, created) VALUES (?,?,?,?)",
                         ("approach-grasp", "obstruction" if i % 2 else "normal", w, "2026-01-01T00:00:00Z"))


def test_cellsup_reads_a_version_1_store_by_migrating_it(tmp_path):
    db = tmp_path / "old.db"
    windows = [np.arange(90, dtype="<f8").reshape(15, 6) + i for i in range(3)]
    _v1_store(db, [w.tobytes() for w in windows])
    res = _cellsup("dataset", "info", str(db), "--json", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    info = json.loads(res.stdout)
    assert info["schema_version"] == SCHEMA_VERSION
    assert info["classes"] == {"approach-grasp": {"normal": 2, "obstruction": 1}}
    with ExampleStore(db, create=False) as store:
        for row, w in zip(store.examples(), windows):
            np.testing.assert_array_equal(row.window, w)  # same numbers, not reinterpreted


def test_a_damaged_row_is_refused_not_misread(tmp_path):
    db = tmp_path / "old.db"
    _v1_store(db, [np.zeros((15, 6)).tobytes(), np.zeros(10).tobytes()])  # second row: 10 values, not 90
    with ExampleStore(db, create=False) as store:
        with pytest.raises(DataError) as exc:
            store.dataset()
    assert exc.value.code == "LD205"
    res = _cellsup("learn", str(db), "--out", str(tmp_path / "r.clp"), cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr
    assert "[LD205]" in res.stderr
    assert not (tmp_path / "r.clp").exists()


def test_a_newer_schema_is_refused_through_the_cli(tmp_path):
    db = tmp_path / "new.db"
    with ExampleStore(db):
        pass
    with sqlite3.connect(db) as conn:
        conn.execute("UPDATE schema_version SET version = ?", (SCHEMA_VERSION + 1,))
    res = _cellsup("dataset", "info", str(db), cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr
    assert f"{db}: [LD202]" in res.stderr


@pytest.mark.slow
def test_programs_creating_one_store_at_once_all_open_it(tmp_path):
    # SQLite refuses the switch to WAL mode at once (no busy wait) while another
    # program is creating the same file: about one opening in 60 failed with a
    # false "locked (waited 10 s)" before the switch was retried
    code = ("import sys\nfrom learning.store import ExampleStore\n"
            "with ExampleStore(sys.argv[1]):\n    print('ok')\n")
    for i in range(20):
        db = tmp_path / f"s{i}.db"
        procs = [subprocess.Popen([sys.executable, "-c", code, str(db)], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True, env=ENV) for _ in range(3)]
        outs = [p.communicate(timeout=60) for p in procs]
        assert [o.strip() for o, _ in outs] == ["ok"] * 3, outs
