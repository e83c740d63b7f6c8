"""The example store: what training appends comes back, old files migrate, bad files are refused."""
from __future__ import annotations

import sqlite3

import numpy as np
import pytest

from learning.formats import load_dataset
from learning.errors import DataError
from learning.store import SCHEMA_VERSION, Example, ExampleStore


def _ex(label="normal", op="approach-ungrasp", seed=0):
    rng = np.random.default_rng(seed)
    return Example(op, label, {"behavior": "normal" if label == "normal" else "failure"},
                   rng.normal(size=(15, 6)), rng.normal(size=(40, 6)), "sim", seed, {"run": seed})


def test_add_and_read_back(tmp_path):
    db = tmp_path / "ex.db"
    with ExampleStore(db) as s:
        ids = [s.add(_ex("normal", seed=1)), s.add(_ex("collision", seed=2)), s.add(_ex("normal", "transfer", 3))]
    assert ids == sorted(ids)
    with ExampleStore(db, create=False) as s:
        rows = s.examples("approach-ungrasp")
        assert [r.label for r in rows] == ["normal", "collision"]
        np.testing.assert_array_equal(rows[1].window, _ex("collision", seed=2).window)
        np.testing.assert_array_equal(rows[1].trace, _ex("collision", seed=2).trace)
        assert rows[1].meta == {"run": 2} and rows[1].seed == 2 and rows[1].source == "sim"
        info = s.info()
    assert info["schema_version"] == SCHEMA_VERSION
    assert info["n_examples"] == 3
    assert info["classes"] == {"approach-ungrasp": {"collision": 1, "normal": 1}, "transfer": {"normal": 1}}
    ds = load_dataset(db, operation="approach-ungrasp")
    assert ds.traces.shape == (2, 15, 6) and ds.operation == "approach-ungrasp"
    assert ds.attributes[1] == {"behavior": "failure"}
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_bad_example_is_refused_and_nothing_written(tmp_path):
    db = tmp_path / "ex.db"
    with ExampleStore(db) as s:
        bad = _ex()
        bad.window = np.zeros((15, 5))
        with pytest.raises(DataError) as e:
            s.add(bad)
        assert e.value.code == "LD203"
        bad = _ex()
        bad.window[3, 2] = np.nan
        with pytest.raises(DataError):
            s.add(bad)
        assert len(s) == 0
        with pytest.raises(DataError) as e:
            s.dataset("approach-ungrasp")
        assert e.value.code == "LD204"


V1 = """
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
CREATE TABLE examples (id INTEGER PRIMARY KEY AUTOINCREMENT, operation TEXT NOT NULL,
                       label TEXT NOT NULL, window BLOB NOT NULL, created TEXT NOT NULL);
"""


def test_v1_store_is_migrated(tmp_path):
    db = tmp_path / "old.db"
    con = sqlite3.connect(db)
    con.executescript(V1)
    w = np.arange(90, dtype="<f8").reshape(15, 6)
    con.execute("INSERT INTO examples(operation, label, window, created) VALUES (?,?,?,?)",
                ("approach-grasp", "obstruction", w.tobytes(), "2026-01-01T00:00:00Z"))
    con.commit()
    con.close()
    with ExampleStore(db) as s:
        assert s.schema_version == 2
        (row,) = s.examples()
        np.testing.assert_array_equal(row.window, w)
        assert row.attributes == {} and row.trace is None
        s.add(_ex("normal", "approach-grasp"))
        assert s.info()["classes"]["approach-grasp"] == {"normal": 1, "obstruction": 1}


def test_newer_schema_and_foreign_files_refused(tmp_path):
    db = tmp_path / "new.db"
    with ExampleStore(db):
        pass
    con = sqlite3.connect(db)
    con.execute("UPDATE schema_version SET version = 99")
    con.commit()
    con.close()
    with pytest.raises(DataError) as e:
        ExampleStore(db)
    assert e.value.code == "LD202"
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(DataError) as e:
        ExampleStore(junk)
    assert e.value.code == "LD201"
    other = tmp_path / "other.db"
    sqlite3.connect(other).executescript("CREATE TABLE t(x);")
    with pytest.raises(DataError) as e:
        ExampleStore(other)
    assert e.value.code == "LD201"
    with pytest.raises(DataError) as e:
        ExampleStore(tmp_path / "missing.db", create=False)
    assert e.value.code == "LD101"


def test_paper_format_examples_keep_their_feature_vectors(tmp_path):
    from learning.dataset import Dataset
    from learning.formats import write_paper

    feats = np.arange(14, dtype=float).reshape(2, 7)
    ds = Dataset(np.zeros((2, 0, 6)), ["normal", "failure/collision"],
                 [{"behavior": "normal"}, {"behavior": "failure", "failure_type": "collision"}],
                 features=feats, feature_names=[f"f{i}" for i in range(7)])
    src = tmp_path / "ex.txt"
    write_paper(ds, src)
    import subprocess
    import sys

    db = tmp_path / "ex.db"
    r = subprocess.run([sys.executable, "-m", "engine", "dataset", "import", str(src), "--out", str(db),
                        "--operation", "transfer"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    back = load_dataset(db)
    np.testing.assert_array_equal(back.features, feats)
    assert back.feature_names == ds.feature_names and back.attributes == ds.attributes


def test_import_is_all_or_nothing(tmp_path):
    db = tmp_path / "ex.db"
    good, bad = _ex(seed=1), _ex(seed=2)
    bad.window = np.zeros((3, 2))
    with ExampleStore(db) as s:
        with pytest.raises(DataError):
            s.add_many([good, bad])
        assert len(s) == 0


def test_a_store_path_that_is_a_symbolic_link_is_refused_and_its_target_left_alone(tmp_path):
    """A link planted under the store's name once had SQLite rewrite the file it led to."""
    from learning.errors import DataError
    from learning.store import ExampleStore

    victim = tmp_path / "elsewhere.txt"
    victim.write_text("precious")
    link = tmp_path / "examples.db"
    link.symlink_to(victim)
    absent = tmp_path / "other.db"
    absent.symlink_to(tmp_path / "made-elsewhere.db")
    for path in (link, absent):
        with pytest.raises(DataError) as err:
            ExampleStore(path)
        assert err.value.code == "LD206" and "symbolic link" in str(err.value)
    assert victim.read_text() == "precious"
    assert not (tmp_path / "made-elsewhere.db").exists()
