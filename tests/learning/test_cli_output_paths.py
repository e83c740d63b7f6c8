"""``cellsup learn|evaluate|dataset`` output paths: where the output goes wrong
(a missing folder, a folder, the input itself) the user gets one diagnostic,
exit 1, and the input is untouched."""
from __future__ import annotations

import re
import sqlite3

import numpy as np
import pytest

from engine.cli import main
from learning.dataset import Dataset
from learning.formats import write_uci
from learning.store import Example, ExampleStore


def _run(capsys, *args):
    capsys.readouterr()
    rc = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return rc, out, err


def _diagnostic(err, code):
    assert re.match(rf"^\S+: \[{code}\] \S", err), err
    assert "Traceback" not in err


@pytest.fixture
def small_uci(tmp_path):
    rng = np.random.default_rng(0)
    T = rng.integers(-50, 50, size=(12, 15, 6)).astype(float)
    T[6:, :, 2] += 200
    p = tmp_path / "syn.data"
    write_uci(Dataset(T, ["normal"] * 6 + ["collision"] * 6), p)
    return p


@pytest.fixture
def store(tmp_path):
    db = tmp_path / "ex.db"
    with ExampleStore(db) as s:
        for i in range(4):
            s.add(Example("approach-ungrasp", "normal" if i % 2 else "collision", {}, np.full((15, 6), float(i))))
    return db


@pytest.mark.parametrize("cmd", ["learn", "export", "plot"])
def test_output_into_a_missing_folder_is_a_diagnostic(capsys, tmp_path, small_uci, store, cmd):
    target = tmp_path / "no-such-folder" / "out"
    args = {"learn": ["learn", small_uci, "--out", target],
            "export": ["dataset", "export", store, "--out", target],
            "plot": ["evaluate", small_uci, "--folds", "2", "--plot", target]}[cmd]
    rc, _, err = _run(capsys, *args)
    assert rc == 1
    _diagnostic(err, "LD1\\d\\d")
    assert str(target) in err
    assert not (tmp_path / "no-such-folder").exists()


def test_output_that_is_a_folder_is_a_diagnostic(capsys, tmp_path, small_uci):
    rc, _, err = _run(capsys, "learn", small_uci, "--out", tmp_path)
    assert rc == 1
    _diagnostic(err, "LD1\\d\\d")


def test_export_over_its_own_store_is_refused(capsys, store):
    """``dataset export ex.db --out ex.db`` used to replace the store with a text file."""
    before = store.read_bytes()
    rc, _, err = _run(capsys, "dataset", "export", store, "--out", store)
    assert rc == 1
    _diagnostic(err, "LD1\\d\\d")
    assert store.read_bytes() == before
    with sqlite3.connect(store) as conn:
        assert conn.execute("SELECT COUNT(*) FROM examples").fetchone() == (4,)


def test_learn_over_its_own_data_is_refused(capsys, small_uci):
    before = small_uci.read_text()
    rc, _, err = _run(capsys, "learn", small_uci, "--out", small_uci)
    assert rc == 1
    _diagnostic(err, "LD1\\d\\d")
    assert small_uci.read_text() == before


def test_import_into_a_missing_folder_says_so(capsys, tmp_path, small_uci):
    rc, _, err = _run(capsys, "dataset", "import", small_uci, "--out", tmp_path / "nowhere" / "ex.db")
    assert rc == 1
    _diagnostic(err, "LD101")
    assert "not an example store" not in err


@pytest.mark.parametrize("extra", [[], ["--folds", "3"], ["--table"]])
def test_evaluate_on_a_single_example_is_a_diagnostic(capsys, tmp_path, extra):
    """Cross-validation of one example has no fold to test on: it was a
    scikit-learn ValueError traceback."""
    p = tmp_path / "one.data"
    write_uci(Dataset(np.ones((1, 15, 6)), ["normal"]), p)
    rc, _, err = _run(capsys, "evaluate", p, *extra)
    assert rc == 1
    _diagnostic(err, "LD113")
    assert err.startswith(str(p))


@pytest.mark.parametrize("cmd", ["info", "learn"])
def test_a_folder_given_as_data_is_named_a_folder(capsys, tmp_path, cmd):
    for name in ("runs.db", "runs.data"):
        d = tmp_path / name
        d.mkdir()
        args = ["dataset", "info", d] if cmd == "info" else ["learn", d, "--out", tmp_path / "r.clp"]
        rc, _, err = _run(capsys, *args)
        assert rc == 1
        _diagnostic(err, "LD101")
        message = err.split("] ", 1)[1]  # the path itself may hold the word
        assert "no such" not in message and ("folder" in message or "directory" in message.lower()), err


def test_rules_and_exports_go_through_a_link(tmp_path, capsys, small_uci, store):
    """``--out /dev/stdout`` (a link to /proc/self/fd/1) with stdout a file or a
    pipe: the output is written through the link, the link stays. Tested on a
    link of its own, so a regression cannot replace the machine's /dev/stdout."""
    for name, args in (("rules.clp", ["learn", small_uci]), ("x.data", ["dataset", "export", store])):
        real = tmp_path / f"real-{name}"
        real.write_text("")
        link = tmp_path / name
        link.symlink_to(real)
        rc, _, err = _run(capsys, *args, "--out", link)
        assert rc == 0, err
        assert link.is_symlink() and real.stat().st_size > 0
    assert "(defrule learned-" in (tmp_path / "real-rules.clp").read_text()
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_a_link_planted_beside_the_output_is_not_written_through(tmp_path, capsys, small_uci, store, victim):
    """The output used to be written first to ``NAME.tmp``, a fixed name: a link planted
    there (a shared folder) had the rules or the export written into the file it leads
    to. The temporary file now gets a fresh name, created exclusively."""
    for name, args in (("rules.clp", ["learn", small_uci]), ("x.data", ["dataset", "export", store])):
        (tmp_path / f"{name}.tmp").symlink_to(victim)
        rc, _, err = _run(capsys, *args, "--out", tmp_path / name)
        assert rc == 0, err
        assert victim.read_text() == "precious user data"
        assert (tmp_path / name).is_file() and not (tmp_path / name).is_symlink()
        assert (tmp_path / name).stat().st_size > 0 and (tmp_path / f"{name}.tmp").is_symlink()


@pytest.mark.parametrize("trees", ["0", "many", "-3"])
def test_learn_with_a_bad_trees_count_is_a_diagnostic(capsys, tmp_path, small_uci, trees):
    out = tmp_path / "r.clp"
    rc, _, err = _run(capsys, "learn", small_uci, "--trees", trees, "--out", out)
    assert rc == 1
    _diagnostic(err, "LD113")
    assert "--trees" in err and not out.exists()
