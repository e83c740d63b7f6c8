"""The example store on damaged, empty, locked and old files, the way
``cellsup`` meets them, and what comes back out of a store."""
from __future__ import annotations

import os
import sqlite3
import threading
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from engine.cli import main
from kb.errors import escape_name
from learning.formats import load_dataset
from learning.errors import DataError
from learning.store import SCHEMA_VERSION, Example, ExampleStore


def _run(capsys, *args):
    capsys.readouterr()
    rc = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return rc, out, err


def _store(db, n=4, op="approach-ungrasp"):
    rng = np.random.default_rng(n)
    with ExampleStore(db) as s:
        for i in range(n):
            s.add(Example(op, "normal" if i % 2 else "collision", {"behavior": "normal"},
                          rng.normal(size=(15, 6)), meta={"i": i}))
    return db


def test_damaged_pages_are_a_diagnostic_not_a_traceback(tmp_path, capsys):
    """A store whose header is fine but whose data pages are overwritten (a bad
    disk, a copy cut short and padded): every command says LD201, exit 1."""
    db = _store(tmp_path / "ex.db", 300)
    data = bytearray(db.read_bytes())
    assert len(data) > 150_000
    data[20_000:120_000] = np.random.default_rng(1).integers(0, 256, 100_000, dtype=np.uint8).tobytes()
    db.write_bytes(bytes(data))
    for args in (["dataset", "info", db], ["learn", db, "--out", tmp_path / "r.clp"],
                 ["dataset", "export", db, "--out", tmp_path / "x.data"]):
        rc, _, err = _run(capsys, *args)
        assert rc == 1, args
        assert err.startswith(f"{db}: [LD20"), err
        assert "Traceback" not in err
    assert not (tmp_path / "r.clp").exists() and not (tmp_path / "x.data").exists()


def test_feature_vectors_of_different_lengths_are_refused(tmp_path):
    db = tmp_path / "ex.db"
    with ExampleStore(db) as s:
        s.add(Example("op", "a", {}, [], meta={"features": [1.0, 2.0], "feature_names": ["f1", "f2"]}))
        with pytest.raises(DataError) as e:  # refused when written (3 values, 2 names) ...
            s.add(Example("op", "b", {}, [], meta={"features": [1.0, 2.0, 3.0], "feature_names": ["f1", "f2"]}))
        assert e.value.code == "LD203"
        for bad in (["x", 1.0], [float("nan"), 1.0], [[1.0], [2.0]], "12"):
            with pytest.raises(DataError):
                s.add(Example("op", "b", {}, [], meta={"features": bad, "feature_names": ["f1", "f2"]}))
        assert len(s) == 1
    with sqlite3.connect(db) as conn:  # ... and when found in a store written otherwise
        conn.execute("INSERT INTO examples(operation, label, window, window_shape, meta, created) "
                     "VALUES ('op', 'b', x'', '0,6', ?, 'now')",
                     ('{"features": [1, 2, 3], "feature_names": ["f1", "f2"]}',))
    with pytest.raises(DataError) as e:
        load_dataset(db)
    assert e.value.code in ("LD203", "LD205")


def test_an_empty_file_is_not_turned_into_a_store_by_reading_it(tmp_path, capsys):
    """``cellsup dataset info empty.db`` (a zero-byte file) must not write a schema into it."""
    db = tmp_path / "empty.db"
    db.write_bytes(b"")
    for args in (["dataset", "info", db], ["learn", db, "--out", tmp_path / "r.clp"]):
        rc, _, err = _run(capsys, *args)
        assert rc == 1 and err.startswith(f"{db}: [LD201]"), err
    assert db.read_bytes() == b""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty.db"]
    # writing to it (import, training) still makes it a store
    with ExampleStore(db) as s:
        assert s.schema_version == SCHEMA_VERSION


def test_a_locked_store_says_it_is_locked(tmp_path, monkeypatch):
    """Another program holding the store (an exclusive lock) is not 'not an example store'."""
    import learning.store as store_mod

    db = _store(tmp_path / "ex.db")
    monkeypatch.setattr(store_mod, "BUSY_TIMEOUT_MS", 200)
    holder = sqlite3.connect(db, isolation_level=None)
    holder.execute("PRAGMA journal_mode=DELETE")
    holder.execute("BEGIN EXCLUSIVE")
    try:
        with pytest.raises(DataError) as e:
            load_dataset(db)
        assert e.value.code == "LD201" and "locked" in str(e.value)
        assert "not an example store" not in str(e.value)
    finally:
        holder.execute("ROLLBACK")
        holder.close()


def test_a_write_to_a_locked_store_is_a_data_error(tmp_path, monkeypatch):
    import learning.store as store_mod

    db = _store(tmp_path / "ex.db")
    monkeypatch.setattr(store_mod, "BUSY_TIMEOUT_MS", 200)
    with ExampleStore(db) as s:
        holder = sqlite3.connect(db, isolation_level=None)
        holder.execute("BEGIN IMMEDIATE")
        try:
            with pytest.raises(DataError) as e:
                s.add(Example("approach-ungrasp", "normal", {}, np.zeros((15, 6))))
            assert e.value.code == "LD201" and "locked" in str(e.value)
        finally:
            holder.execute("ROLLBACK")
            holder.close()
        # the store is still usable once the other writer is done
        s.add(Example("approach-ungrasp", "normal", {}, np.zeros((15, 6))))
        assert len(s) == 5


V1 = """
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
CREATE TABLE examples (id INTEGER PRIMARY KEY AUTOINCREMENT, operation TEXT NOT NULL,
                       label TEXT NOT NULL, window BLOB NOT NULL, created TEXT NOT NULL);
"""


def test_a_store_migrated_by_another_process_meanwhile_opens(tmp_path):
    """Two programs open a version-1 store at once (training starts while
    ``dataset info`` looks): the second must not migrate it again."""
    db = tmp_path / "old.db"
    with sqlite3.connect(db) as conn:
        conn.execute("PRAGMA journal_mode=WAL")
        conn.executescript(V1)
        conn.execute("INSERT INTO examples(operation, label, window, created) VALUES ('op', 'normal', ?, 'now')",
                     (np.zeros((15, 6)).tobytes(),))
    holder = sqlite3.connect(db, isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")  # the first program, in the middle of its migration
    result: dict = {}

    def second():
        try:
            with ExampleStore(db) as s:
                result["version"] = s.schema_version
                result["n"] = len(s.examples())
        except Exception as exc:  # noqa: BLE001 - reported by the assertion below
            result["error"] = exc

    t = threading.Thread(target=second)
    t.start()
    time.sleep(0.5)  # the second program has read version 1 and waits for the lock
    for ddl in ("ALTER TABLE examples ADD COLUMN attributes TEXT NOT NULL DEFAULT '{}'",
                "ALTER TABLE examples ADD COLUMN window_shape TEXT NOT NULL DEFAULT '15,6'",
                "ALTER TABLE examples ADD COLUMN trace BLOB", "ALTER TABLE examples ADD COLUMN trace_shape TEXT",
                "ALTER TABLE examples ADD COLUMN source TEXT NOT NULL DEFAULT ''",
                "ALTER TABLE examples ADD COLUMN seed INTEGER",
                "ALTER TABLE examples ADD COLUMN meta TEXT NOT NULL DEFAULT '{}'",
                "DELETE FROM schema_version", "INSERT INTO schema_version VALUES (2)"):
        holder.execute(ddl)
    holder.execute("COMMIT")
    holder.close()
    t.join(timeout=30)
    assert "error" not in result, result.get("error")
    assert result == {"version": 2, "n": 1}


def test_a_store_of_several_operations_needs_one_chosen(tmp_path, capsys):
    """Learning from a store that holds two operations used to mix their examples
    into one rule set silently; now the user picks one."""
    db = _store(tmp_path / "ex.db", 4, "approach-ungrasp")
    with ExampleStore(db) as s:
        s.add(Example("transfer", "normal", {}, np.zeros((15, 6))))
    rc, _, err = _run(capsys, "learn", db, "--out", tmp_path / "r.clp")
    assert rc == 1 and err.startswith(f"{db}: [LD204]") and "--operation" in err, err
    assert not (tmp_path / "r.clp").exists()
    ds = load_dataset(db, operation="approach-ungrasp")
    assert len(ds) == 4 and ds.operation == "approach-ungrasp"


# ---- what is stored comes back identical
label_st = st.text(st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=12)
float_st = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rows=st.lists(st.tuples(label_st, st.dictionaries(label_st, label_st, max_size=3),
                               st.lists(float_st, min_size=90, max_size=90),
                               st.none() | st.integers(1, 30)), min_size=1, max_size=5))
def test_examples_come_back_identical(tmp_path, rows):
    db = tmp_path / f"rt-{os.getpid()}-{time.monotonic_ns()}.db"
    with ExampleStore(db) as s:
        for label, attrs, values, T in rows:
            w = np.array(values).reshape(15, 6)
            trace = None if T is None else np.tile(w[:1], (T, 1))
            s.add(Example("op", label, attrs, w, trace, "src", 7, {"k": label}))
    with ExampleStore(db, create=False) as s:
        back = s.examples()
    assert len(back) == len(rows)
    for got, (label, attrs, values, T) in zip(back, rows):
        assert got.label == label and got.attributes == attrs and got.meta == {"k": label}
        np.testing.assert_array_equal(got.window, np.array(values).reshape(15, 6))
        assert (got.trace is None) == (T is None)
        if T is not None:
            assert got.trace.shape == (T, 6)
    # a data set made of them refuses names that hold a control or invisible character (LD114)
    names = [r[0] for r in rows] + [t for r in rows for kv in r[1].items() for t in kv]
    if any(escape_name(t) != t for t in names):
        with pytest.raises(DataError) as info:
            load_dataset(db)
        assert info.value.code == "LD114"
        return
    ds = load_dataset(db)
    assert ds.labels == [r[0] for r in rows] and ds.attributes == [r[1] for r in rows]


def test_a_numpy_seed_is_stored_as_the_number(tmp_path):
    """A seed drawn with numpy (np.int64) was bound by sqlite3 as an 8-byte BLOB
    and read back as bytes."""
    db = tmp_path / "ex.db"
    with ExampleStore(db) as s:
        s.add(Example("op", "a", {}, np.zeros((15, 6)), seed=np.random.default_rng(0).integers(1, 2**40)))
        s.add(Example("op", "a", {}, np.zeros((15, 6)), seed=np.int32(7), meta={"episode": np.int64(3),
                                                                                   "t": np.float32(0.5)}))
        for bad in ("7", 1.5, True):
            with pytest.raises(DataError) as e:
                s.add(Example("op", "a", {}, np.zeros((15, 6)), seed=bad))
            assert e.value.code == "LD203"
    with ExampleStore(db, create=False) as s:
        rows = s.examples()
    assert [type(r.seed) for r in rows] == [int, int] and rows[1].seed == 7
    assert rows[0].seed == int(np.random.default_rng(0).integers(1, 2**40))
    assert rows[1].meta == {"episode": 3, "t": 0.5}


def test_real_data_through_a_store_comes_back_identical(uci_dir, tmp_path, capsys):
    """LP1 and LP4 imported into one store and exported again: the same labels and numbers."""
    from learning.formats import read_uci

    db = tmp_path / "ex.db"
    for name in ("lp1", "lp4"):
        rc, _, err = _run(capsys, "dataset", "import", uci_dir / f"{name}.data", "--out", db, "--operation", name)
        assert rc == 0, err
    for name in ("lp1", "lp4"):
        out = tmp_path / f"{name}.data"
        rc, _, err = _run(capsys, "dataset", "export", db, "--operation", name, "--out", out)
        assert rc == 0, err
        want, got = read_uci(uci_dir / f"{name}.data"), read_uci(out)
        assert got.labels == want.labels
        np.testing.assert_array_equal(got.traces, want.traces)


@pytest.mark.parametrize("version", ["0", "-1", "'two'", "2.5"])
def test_a_schema_version_that_is_no_known_version_is_refused(tmp_path, capsys, version):
    db = _store(tmp_path / "ex.db", 1)
    with sqlite3.connect(db) as conn:
        conn.execute(f"UPDATE schema_version SET version = {version}")
    rc, _, err = _run(capsys, "dataset", "info", db)
    assert rc == 1 and err.startswith(f"{db}: [LD20"), err
    assert "Traceback" not in err
