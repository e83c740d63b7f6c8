"""Bad training data through the command line: ``path:line: [LDxxx] message``,
exit 1, no traceback, and no partial rows in a store after a failed import.

The corpus is ``tests/learning/bad/``; UCI and paper-format files cannot carry
a header comment, so the expected code and line of each are in :data:`EXPECT`
(``None``: a file-level problem without a line).
"""
from __future__ import annotations

import os
import re
import sqlite3
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from engine.cli import main
from learning.store import Example, ExampleStore

BAD = Path(__file__).parent / "bad"

EXPECT = {
    "uci-truncated.data": ("LD104", 30),
    "uci-wrong-columns.data": ("LD103", 23),
    "uci-not-a-number.data": ("LD103", 24),
    "uci-nan.data": ("LD103", 4),
    "uci-empty.data": ("LD105", None),
    "uci-blank-lines.data": ("LD105", None),
    "uci-label-with-space.data": ("LD102", 19),
    "uci-too-many-samples.data": ("LD104", 17),
    "uci-sample-before-label.data": ("LD102", 1),
    "uci-binary.data": ("LD101", 2),
    "paper-no-terminator.txt": ("LD108", 3),
    "paper-not-a-number.txt": ("LD107", 2),
    "paper-bad-attribute.txt": ("LD106", 3),
    "paper-width-mismatch.txt": ("LD108", 3),
    "paper-feature-names.txt": ("LD108", 1),
    "paper-text-after-dot.txt": ("LD108", 2),
    "paper-vector-first.txt": ("LD102", 1),
    "not-a-store.db": ("LD201", None),
}
DATA = [n for n in EXPECT if not n.endswith(".db")]


def _cellsup(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    """The real program in a child process (exit code, no traceback)."""
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True,
                          timeout=60, cwd=cwd, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))


@pytest.fixture
def cli(monkeypatch, capsys):
    """The same ``cellsup`` entry point in this process (no interpreter start per
    file); an exception escaping ``main`` would fail the test with its traceback."""
    def run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
        monkeypatch.chdir(cwd)
        capsys.readouterr()
        rc = main(list(args))
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(args, rc, out, err)
    return run


def _assert_diagnostic(res: subprocess.CompletedProcess, name: str) -> None:
    code, line = EXPECT[name]
    assert res.returncode == 1, f"exit {res.returncode}\n{res.stdout}\n{res.stderr}"
    assert "Traceback" not in res.stderr, res.stderr
    where = name if line is None else f"{name}:{line}"
    assert res.stderr.startswith(f"{where}: [{code}] "), res.stderr
    assert all(re.match(r"^\S+: \[LD\d{3}\] \S", ln) for ln in res.stderr.splitlines()), res.stderr


def test_table_and_corpus_agree():
    assert sorted(EXPECT) == sorted(p.name for p in BAD.iterdir())


@pytest.mark.parametrize("name", sorted(EXPECT))
def test_dataset_info_reports_the_problem(name, cli):
    _assert_diagnostic(cli("dataset", "info", name, cwd=BAD), name)


@pytest.mark.parametrize("name", ["uci-truncated.data", "paper-not-a-number.txt", "not-a-store.db"])
def test_dataset_info_in_a_child_process(name):
    _assert_diagnostic(_cellsup("dataset", "info", name, cwd=BAD), name)


def _store_with_rows(path: Path, n: int) -> list[int]:
    rng = np.random.default_rng(0)
    with ExampleStore(path) as store:
        return [store.add(Example("approach-ungrasp", "normal", {"behavior": "normal"}, rng.normal(size=(15, 6))))
                for _ in range(n)]


def _rows(path: Path) -> list[tuple]:
    with sqlite3.connect(path) as conn:
        return conn.execute("SELECT id, operation, label, window FROM examples ORDER BY id").fetchall()


@pytest.mark.parametrize("name", DATA)
def test_failed_import_leaves_the_store_as_it_was(name, tmp_path, cli):
    db = tmp_path / "store.db"
    _store_with_rows(db, 3)
    before = _rows(db)
    res = cli("dataset", "import", name, "--out", str(db), cwd=BAD)
    _assert_diagnostic(res, name)
    assert _rows(db) == before
    with sqlite3.connect(db) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)


def test_failed_import_creates_no_store(tmp_path):
    db = tmp_path / "new.db"
    res = _cellsup("dataset", "import", "uci-truncated.data", "--out", str(db), cwd=BAD)
    _assert_diagnostic(res, "uci-truncated.data")
    assert not db.exists()


def test_import_that_fails_while_writing_leaves_no_partial_rows(tmp_path):
    """add_many validates every example before it writes one, and writes in one
    transaction: a bad example in the middle of a batch adds nothing."""
    db = tmp_path / "store.db"
    _store_with_rows(db, 2)
    before = _rows(db)
    good = Example("approach-ungrasp", "normal", {}, np.zeros((15, 6)))
    bad = Example("approach-ungrasp", "normal", {}, np.full((15, 6), np.nan))
    with ExampleStore(db) as store:
        with pytest.raises(Exception) as exc:
            store.add_many([good, good, bad, good])
    assert getattr(exc.value, "code", None) == "LD203"
    assert _rows(db) == before
