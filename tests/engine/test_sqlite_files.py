"""SQLite files a user hands cellsup are opened only when nothing in or beside
them can act: a link at the journal's WAL or WAL-index name (SQLite opens them
by name, later) gave a raw traceback; a trigger or view stored in a journal or
example store ran on a read and hung the command (red team)."""
from __future__ import annotations

import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]
_PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"


@pytest.mark.parametrize("suffix", ["-shm", "-wal", "-journal"])
def test_a_link_beside_the_journal_is_refused_with_nothing_made(suffix, tmp_path):
    from engine.journal import Journal, JournalError
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    (tmp_path / f"J.db{suffix}").symlink_to(victim)
    with pytest.raises(JournalError) as info:
        Journal(tmp_path / "J.db")
    assert info.value.code == "JN106" and f"J.db{suffix}" in str(info.value) and "symbolic link" in str(info.value)
    assert not (tmp_path / "J.db").exists() and victim.read_text() == "precious"


@pytest.mark.slow
def test_cellsup_run_with_links_at_the_wal_names_is_a_clear_error(tmp_path):
    for suffix in ("-shm", "-wal"):
        (tmp_path / f"victim{suffix}.txt").write_text("precious")
        (tmp_path / f"J.db{suffix}").symlink_to(tmp_path / f"victim{suffix}.txt")
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(_PLAN), "--journal", str(tmp_path / "J.db"),
                          "--nominal-runs", "0"], capture_output=True, text=True, timeout=240, cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert "[JN106]" in res.stderr and "J.db-" in res.stderr, res.stderr
    assert not (tmp_path / "J.db").exists()


def _hostile_journal(tmp_path: Path, what: str) -> Path:
    from engine.journal import Journal
    path = tmp_path / "j.db"
    Journal(path).close()
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE zz_big (x)")
    db.executemany("INSERT INTO zz_big VALUES (?)", [(i,) for i in range(1000)])
    if what == "view":
        db.execute("ALTER TABLE meta RENAME TO zz_meta")
        db.execute("CREATE VIEW meta(key, value) AS SELECT 'schema_version', count(*) "
                   "FROM zz_big a, zz_big b, zz_big c, zz_big d")
    else:
        db.execute("CREATE TRIGGER zz_t BEFORE INSERT ON events BEGIN "
                   "SELECT count(*) FROM zz_big a, zz_big b, zz_big c, zz_big d; END")
    db.commit()
    db.close()
    return path


@pytest.mark.parametrize("what", ["view", "trigger"])
def test_a_journal_holding_sql_that_would_run_is_refused(what, tmp_path):
    path = _hostile_journal(tmp_path, what)
    res = subprocess.run([sys.executable, "-m", "engine", "explain", "--event", "1", "--journal", str(path)],
                         capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"[JN106] it holds a {what}" in res.stderr, res.stderr
    from engine.journal import Journal, JournalError
    with pytest.raises(JournalError, match=f"it holds a {what}"):
        Journal(path)


def test_an_example_store_holding_a_trigger_is_refused(tmp_path):
    from learning.store import ExampleStore
    from learning.errors import DataError
    path = tmp_path / "h.db"
    ExampleStore(path).close()
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE zz_big (x)")
    db.execute("CREATE TRIGGER zz_t BEFORE DELETE ON schema_version BEGIN SELECT count(*) FROM zz_big a, zz_big b; END")
    db.commit()
    db.close()
    with pytest.raises(DataError) as info:
        ExampleStore(path, create=False)
    assert info.value.code == "LD206" and "it holds a trigger ('zz_t')" in str(info.value)


def test_a_journal_name_holding_a_question_mark_opens_that_file_read_only(tmp_path):
    from engine.journal import Journal, JournalError, open_readonly
    weird = tmp_path / "j.db?mode=rwc&"
    Journal(weird).close()
    db = open_readonly(weird)
    with pytest.raises(sqlite3.OperationalError, match="readonly"):
        db.execute("CREATE TABLE zz (x)")
    db.close()
    with pytest.raises(JournalError) as info:
        open_readonly(tmp_path / "j.db")   # the prefix is no journal of its own
    assert info.value.code == "JN100"


@pytest.mark.parametrize("events, runs", [("deep", None), ("[1]", None), (None, "[2]")],
                         ids=["deep", "a list", "a run's list"])
def test_a_damaged_journal_is_a_clear_error_not_a_traceback(events, runs, tmp_path):
    from engine.journal import JournalError, explain_event
    path = tmp_path / "j.db"
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(_PLAN), "--journal", str(path),
                          "--nominal-runs", "0"], capture_output=True, text=True, timeout=240, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    db = sqlite3.connect(path)
    deep = "[" * 100000 + "]" * 100000
    if events is not None:
        db.execute("UPDATE events SET data = ? WHERE id = 1", (deep if events == "deep" else events,))
    if runs is not None:
        db.execute("UPDATE runs SET data = ?", (runs,))
    db.commit()
    db.close()
    res = subprocess.run([sys.executable, "-m", "engine", "explain", "--event", "1", "--journal", str(path)],
                         capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert "[JN107] damaged journal:" in res.stderr, res.stderr
    with pytest.raises(JournalError, match="damaged journal"):
        explain_event(path, 1)


@pytest.mark.parametrize("sql, what", [
    ("CREATE INDEX zz_slow ON events(length(printf('%.*c', 2000, 'x')))", "index 'zz_slow' is computed"),
    ("CREATE INDEX zz_part ON events(kind) WHERE length(kind) > 0", "index 'zz_part' is computed"),
    ("CREATE TABLE zz_c (x CHECK (length(zeroblob(10)) > 0))", "table 'zz_c' checks or fills"),
    ("CREATE TABLE zz_d (x DEFAULT (printf('%.*c', 2000, 'x')))", "table 'zz_d' checks or fills")])
def test_sql_an_index_or_a_table_evaluates_on_a_write_is_refused(sql, what, tmp_path):
    from engine.journal import Journal, JournalError
    path = tmp_path / "j.db"
    Journal(path).close()
    db = sqlite3.connect(path)
    db.execute(sql)
    db.commit()
    db.close()
    with pytest.raises(JournalError, match=what) as info:
        Journal(path)
    assert info.value.code == "JN106"


def test_cellsups_own_files_pass_the_schema_check(tmp_path):
    from engine.journal import Journal, open_readonly
    from learning.store import ExampleStore
    Journal(tmp_path / "j.db").close()
    Journal(tmp_path / "j.db").close()
    open_readonly(tmp_path / "j.db").close()
    ExampleStore(tmp_path / "s.db").close()
    ExampleStore(tmp_path / "s.db", create=False).close()


def test_a_firing_record_keeps_long_texts_cut_and_many_firings_counted(tmp_path):
    """A --rules file firing 3,000 times on a fact holding a 64 KiB string
    wrote 198 MB into the journal (red team): each text of a firing's facts
    is kept up to 4,096 characters, and at most 2,000 firings an event."""
    from engine.journal import Journal
    from engine.journal.store import MAX_FIRINGS
    path = tmp_path / "j.db"
    j = Journal(path, firing_budget=64 << 20)  # the run's budget is another test's
    big = {"__template": "zz-big", "__index": 1, "implied": ["x" * 65536] * 4}
    j.record("deviation", firings=[{"rule": "zz-loop", "matched": [big], "asserted": []}] * 3000)
    j.close()
    db = sqlite3.connect(path)
    rows = db.execute("SELECT rule, length(matched) FROM firings ORDER BY seq").fetchall()
    db.close()
    assert len(rows) == MAX_FIRINGS + 1 and rows[-1][0] == (
        "(1000 more firings not journaled: an event journals at most 2000 firings)")
    assert max(n for _, n in rows) < 5 * 4200 and path.stat().st_size < 64 << 20
