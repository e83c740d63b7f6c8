"""The learn, evaluate and dataset commands, run as a user runs them."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from learning.dataset import Dataset

from learning.formats import write_uci
from learning.synthetic import make_traces


def _cellsup(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


@pytest.fixture(scope="module")
def uci_file(tmp_path_factory):
    T, y = make_traces(90, seed=5, noise=4.0)
    p = tmp_path_factory.mktemp("data") / "syn.data"
    write_uci(Dataset(np.round(T), list(y)), p)
    return p


def test_learn_writes_loadable_rules_and_json(uci_file, tmp_path):
    out = tmp_path / "learned-approach-grasp.clp"
    r = _cellsup("learn", str(uci_file), "--spec", "approach-grasp", "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    text = out.read_text()
    # one defrule per rule; a vote of trees (members chosen "auto") adds its tally rule
    tally = "(defrule learned-approach-grasp-tally" in text
    assert summary["n_rules"] == text.count("(defrule learned-approach-grasp-") - tally
    assert tally == (summary["settings"]["members"] > 1)
    assert summary["n_examples"] == 90 and summary["domain"] == "approach-grasp"
    # a flat model with a spec asserts the label's attribute values
    assert "(attribute behavior)" in out.read_text()


def test_learn_skil_prints_hierarchy(uci_file, tmp_path):
    r = _cellsup("learn", str(uci_file), "--algorithm", "skil", "--spec", "approach-grasp",
                 "--out", str(tmp_path / "s.clp"), "--print-rules")
    assert r.returncode == 0, r.stderr
    assert "concept hierarchy:" in r.stdout and "⇒ behavior(x, " in r.stdout


@pytest.mark.slow
def test_evaluate_json_table_and_plot(uci_file, tmp_path):
    png = tmp_path / "fig21.png"
    r = _cellsup("evaluate", str(uci_file), "--folds", "3", "--table", "--spec", "approach-grasp",
                 "--plot", str(png), "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert {"error_rate", "n_examples", "n_rules"} <= set(out)
    assert out["method"] == "3-fold" and out["n_examples"] == 90
    assert set(out["table"]) == {"CONDIS R1.1 R5.1", "CONDIS R1.1 R5.2", "CONDIS R1.2 R5.1", "CONDIS R1.2 R5.2",
                                 "CONDIS auto", "SKIL"}
    # the settings the defaults chose: on all examples, and how often each in the folds
    assert {"stop", "transform_features", "partition"} <= set(out["settings"])
    assert sum(out["fold_settings"].values()) == 3
    assert png.is_file()
    r = _cellsup("evaluate", str(uci_file), "--folds", "3", "--table")
    assert r.returncode == 0 and "Number of Decisions per Rule" in r.stdout


@pytest.mark.slow
def test_dataset_import_info_export_round_trip(uci_file, tmp_path):
    db = tmp_path / "ex.db"
    r = _cellsup("dataset", "import", str(uci_file), "--out", str(db), "--spec", "approach-grasp")
    assert r.returncode == 0, r.stderr
    r = _cellsup("dataset", "info", str(db), "--json")
    info = json.loads(r.stdout)
    assert info["schema_version"] == 2 and info["n_examples"] == 90
    assert set(info["classes"]) == {"approach-grasp"}
    back = tmp_path / "back.data"
    r = _cellsup("dataset", "export", str(db), "--format", "uci", "--out", str(back))
    assert r.returncode == 0, r.stderr
    assert back.read_text() == uci_file.read_text()
    # the store is a DATA argument like any file; SKIL reads the attributes stored with the examples
    r = _cellsup("learn", str(db), "--algorithm", "skil", "--out", str(tmp_path / "x.clp"), "--spec", "approach-grasp")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("args, code", [
    (["learn", "MISSING.data", "--out", "x.clp"], "LD101"),
    (["learn", "BAD", "--out", "x.clp"], "LD103"),
    (["learn", "GOOD", "--algorithm", "skil", "--out", "x.clp"], "LD112"),
    (["evaluate", "GOOD", "--spec", "no-such-domain"], "LD112"),
    (["dataset", "info", "MISSING.db"], "LD101"),
])
def test_bad_input_is_one_line_no_traceback_exit_1(uci_file, tmp_path, args, code):
    bad = tmp_path / "bad.data"
    bad.write_text("normal\n1 2 3\n")
    args = [str(tmp_path / a) if a.startswith("MISSING") else a for a in args]
    args = [str(bad) if a == "BAD" else str(uci_file) if a == "GOOD" else a for a in args]
    r = _cellsup(*args, cwd=tmp_path)
    assert r.returncode == 1
    assert "Traceback" not in r.stderr and f"[{code}]" in r.stderr
    assert not (tmp_path / "x.clp").exists()


def test_learn_a_vote_of_trees_prints_it_and_writes_its_tally(uci_file, tmp_path):
    out = tmp_path / "v.clp"
    r = _cellsup("learn", str(uci_file), "--trees", "5", "--out", str(out), "--print-rules")
    assert r.returncode == 0, r.stderr
    assert "settings: vote of 5 bagged trees" in r.stdout and "⇒ vote " in r.stdout
    text = out.read_text()
    assert "(defrule learned-syn-tally" in text
    assert "Condis(members=5)" in text
