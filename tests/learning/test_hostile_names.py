"""A store or data file someone else wrote cannot drive the terminal through its
class, attribute or operation names, nor end `learn` in a traceback."""
from __future__ import annotations

import sqlite3

import numpy as np
import pytest

from engine.cli import main
from learning.dataset import Dataset
from learning.errors import DataError
from learning.store import Example, ExampleStore


def _store(path, n=12):
    rng = np.random.default_rng(0)
    with ExampleStore(path) as store:
        store.add_many([Example("approach-ungrasp", ("normal", "collision")[i % 2], {},
                                rng.normal(size=(15, 6)) + 3 * (i % 2)) for i in range(n)])
    return path


def _rename(path, sql):
    con = sqlite3.connect(path)
    with con:
        con.execute(sql)
    con.close()


def test_dataset_info_shows_a_stores_names_escaped(tmp_path, capsys):
    db = _store(tmp_path / "s.db")
    _rename(db, "UPDATE examples SET operation = 'zz' || char(27) || ']0;PWNED' || char(7) || 'op', "
                "label = label || char(27) || '[31m'")
    assert main(["dataset", "info", str(db)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out
    assert "  zz\\x1b]0;PWNED\\x07op: 12" in out.splitlines()


def test_learning_from_names_with_control_characters_is_refused(tmp_path, capsys):
    db = _store(tmp_path / "s.db")
    _rename(db, "UPDATE examples SET label = label || char(27) || '[31m' WHERE label = 'collision'")
    assert main(["evaluate", str(db)]) == 1
    err = capsys.readouterr().err
    assert "[LD114] label 'collision\\x1b[31m' holds a control or invisible character" in err
    assert "\x1b" not in err and "Traceback" not in err
    with pytest.raises(DataError) as info:
        Dataset(np.zeros((1, 15, 6)), ["ok"], [{"zone\u202e": "a"}])
    assert info.value.code == "LD114"


def test_learn_refuses_a_class_that_is_no_clips_symbol_and_writes_nothing(tmp_path, capsys):
    db = _store(tmp_path / "s.db")
    _rename(db, "UPDATE examples SET label = 'b\"a) (system \"touch x\")' WHERE label = 'collision'")
    out = tmp_path / "out.clp"
    assert main(["learn", str(db), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "[LD115]" in err and "is not a CLIPS symbol" in err and "Traceback" not in err
    assert not out.exists()
