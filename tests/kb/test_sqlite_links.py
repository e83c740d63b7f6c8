"""The journal and the example store are opened through kb.fileio.connect_sqlite: a link
planted under their name between the check of the name and SQLite's open (someone who can
write the folder, swapping in a loop) never gets the database created or written where it
leads. The swap runs in its own process, bounded in time."""
from __future__ import annotations

import sqlite3
import subprocess
import sys
import time

import pytest

from engine.journal.store import Journal
from kb.errors import CellsupError
from kb.fileio import LinkedDatabase, connect_sqlite
from learning.store import ExampleStore

SWAPPER = """
import os, sys, time
name, target, until = sys.argv[1], sys.argv[2], time.monotonic() + float(sys.argv[3])
while time.monotonic() < until:
    try:
        os.symlink(target, name)
    except FileExistsError:
        pass
    if os.path.islink(name):     # only its own link: the real file is the victim's to remove
        try:
            os.unlink(name)
        except FileNotFoundError:
            pass
"""


def _tables(db):
    with sqlite3.connect(db) as conn:
        return conn.execute("SELECT name FROM sqlite_master").fetchall()


def _race(tmp_path, open_and_write, seconds, enough=lambda opened, refused: True, most=30.0):
    """Open ``x.db`` and write it, again and again, while another process plants and removes
    a link to the user's ``other.db`` under that name; (opened, refused) counts. It races
    ``seconds``, then on until ``enough(opened, refused)`` holds or ``most`` seconds have
    passed: on a loaded machine the swapper may start late."""
    name, other = tmp_path / "x.db", tmp_path / "other.db"
    with sqlite3.connect(other) as conn:      # the user's own database, elsewhere
        conn.execute("CREATE TABLE mine (v)")
    swapper = subprocess.Popen([sys.executable, "-c", SWAPPER, str(name), str(other), str(most + 0.5)])
    opened = refused = 0
    try:
        start = time.monotonic()
        while True:
            spent = time.monotonic() - start
            if spent >= most or (spent >= seconds and enough(opened, refused)):
                break
            try:
                open_and_write(name)
                opened += 1
            except (LinkedDatabase, CellsupError) as exc:
                assert getattr(exc, "code", "JN106") in ("JN106", "LD206"), exc
                refused += 1
            for f in (name, tmp_path / "x.db-wal", tmp_path / "x.db-shm"):
                if not f.is_symlink():
                    f.unlink(missing_ok=True)
    finally:
        swapper.terminate()
        swapper.wait(timeout=10)
    assert [t[0] for t in _tables(other)] == ["mine"]   # nothing of ours went into it
    return opened, refused


def _connect_and_write(name):
    conn = connect_sqlite(name)
    try:
        conn.execute("CREATE TABLE ours (v)")
    finally:
        conn.close()


def test_a_link_swapped_in_while_connect_sqlite_opens_never_gets_written(tmp_path):
    opened, refused = _race(tmp_path, _connect_and_write, 3.0, enough=lambda o, r: o > 0 and r > 0)
    assert opened > 0 and refused > 0


@pytest.mark.parametrize("opener", [Journal, ExampleStore], ids=["journal", "store"])
def test_the_journal_and_the_store_open_through_it(tmp_path, opener):
    opened, refused = _race(tmp_path, lambda name: opener(name).close(), 2.0, enough=lambda o, r: o + r > 0)
    assert opened + refused > 0


def test_connect_sqlite_refuses_a_link_and_creates_nothing_where_it_leads(tmp_path):
    (tmp_path / "link.db").symlink_to(tmp_path / "missing.db")
    with pytest.raises(LinkedDatabase) as info:
        connect_sqlite(tmp_path / "link.db")
    assert info.value.why.startswith("a symbolic link (to ")
    assert not (tmp_path / "missing.db").exists()
    with pytest.raises(sqlite3.OperationalError):     # create=False: a missing file is not made
        connect_sqlite(tmp_path / "absent.db", create=False)
    assert not (tmp_path / "absent.db").exists()
    conn = connect_sqlite(tmp_path / "real.db")
    conn.execute("CREATE TABLE t (x)")
    conn.close()
    assert (tmp_path / "real.db").is_file() and not (tmp_path / "real.db").is_symlink()
