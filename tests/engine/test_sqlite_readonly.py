"""SQLite files read as data are never written, and each statement on them has
a time budget.

``cellsup dataset info`` and ``evaluate``/``learn`` on a store opened an old
(version 1) store to migrate it in place: a command asked only to read a file
rewrote it (and ran the file's own SQL, had it any, on that write). Now a store
opened to be read is opened read-only and an old one is migrated in a copy in
memory: the file and its folder stay byte for byte as they were. A statement
on a file opened read-only (a store read as data, a journal ``explain``
reads) is interrupted past its time budget by SQLite's progress handler.
"""
from __future__ import annotations

import hashlib
import json
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from kb.fileio import connect_sqlite_readonly
from learning.errors import DataError
from learning.store import SCHEMA_VERSION, ExampleStore

ROOT = Path(__file__).resolve().parents[2]

V1 = """
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
CREATE TABLE examples (id INTEGER PRIMARY KEY AUTOINCREMENT, operation TEXT NOT NULL,
                       label TEXT NOT NULL, window BLOB NOT NULL, created TEXT NOT NULL);
"""


def _v1_store(path: Path, n: int = 6) -> None:
    with sqlite3.connect(path) as conn:
        conn.executescript(V1)
        for i in range(n):
            conn.execute("INSERT INTO examples(operation, label, window, created) VALUES (?,?,?,?)",
                         ("approach-grasp", "obstruction" if i % 2 else "normal",
                          (np.arange(90, dtype="<f8") + i).tobytes(), "2026-01-01T00:00:00Z"))
    conn.close()


def _folder(path: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(path.iterdir())}


def _cellsup(*args, cwd):
    return subprocess.run([sys.executable, "-m", "engine", *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


@pytest.mark.parametrize("command", [["dataset", "info", "DB", "--json"], ["evaluate", "DB", "--folds", "2"]])
def test_reading_an_old_store_leaves_the_file_as_it_was(tmp_path, command):
    data = tmp_path / "data"
    data.mkdir()
    db = data / "old.db"
    _v1_store(db)
    before = _folder(data)
    res = _cellsup(*[db if a == "DB" else a for a in command], cwd=tmp_path)
    assert res.returncode == 0, res.stderr[-2000:]
    if command[0] == "dataset":
        info = json.loads(res.stdout)
        assert info["schema_version"] == SCHEMA_VERSION and info["n_examples"] == 6
    assert _folder(data) == before   # not migrated, no WAL switch, no -wal/-shm left


def test_a_store_opened_to_be_read_refuses_writes(tmp_path):
    db = tmp_path / "old.db"
    _v1_store(db, 2)
    before = db.read_bytes()
    with ExampleStore(db, create=False) as store:
        assert [e.window[0, 0] for e in store.examples()] == [0.0, 1.0]   # the same numbers
        with pytest.raises(DataError) as info:
            store.add(store.examples()[0])
    assert info.value.code == "LD201" and "opened to be read" in str(info.value)
    assert db.read_bytes() == before
    with ExampleStore(db) as store:   # opened to be written, it is migrated in place as before
        assert store.schema_version == SCHEMA_VERSION


def test_a_statement_on_a_file_read_as_data_has_a_time_budget(tmp_path):
    db = tmp_path / "x.db"
    sqlite3.connect(db).close()
    conn = connect_sqlite_readonly(db, statement_seconds=0.5)
    t0 = time.monotonic()
    with pytest.raises(sqlite3.OperationalError, match="interrupted"):
        conn.execute("WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT count(*) FROM c"
                     ).fetchone()
    assert conn.over_budget and time.monotonic() - t0 < 10
    assert conn.execute("SELECT 1").fetchone() == (1,) and not conn.over_budget   # the next one has its own
    conn.close()
