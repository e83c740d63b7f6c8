"""cellsup cell show / snapshot and cellsup train, run through the real CLI."""
from __future__ import annotations

import json
import sqlite3

import numpy as np

from engine.cli import main


def test_cell_show_text_and_json(capsys):
    assert main(["cell", "show", "blearn_robot"]) == 0
    out = capsys.readouterr().out
    assert "frame blearn_robot  (is_a assembly_robot)" in out
    assert "current_tool: value: \"gripper_1\"  [inherited from blearn_assembly_role via plays:blearn_assembly_role]" in out
    assert "controlled_by: intransitive, inverse controls, inherits inclusion(move_wc" in out
    assert main(["cell", "show", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    slot = d["frames"]["scara_1"]["slots"]["move_wc"]
    assert slot["inherited"] and slot["via"] == ["controlled_by:scara_ctrl_1"]
    assert d["relations"]["plays"]["inherits"] == ["main_attributes"]


def test_cell_show_unknown_frame_is_an_error(capsys):
    assert main(["cell", "show", "robot_9"]) == 1
    assert "no frame 'robot_9'" in capsys.readouterr().err


def test_snapshot_writes_a_png(tmp_path, capsys):
    out = tmp_path / "cell.png"
    assert main(["cell", "snapshot", "--png", str(out), "--size", "160x120", "--operation", "transfer"]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 2000
    assert int.from_bytes(data[16:20], "big") == 160 and int.from_bytes(data[20:24], "big") == 120


def test_train_appends_each_episode_to_the_store(tmp_path, capsys):
    from learning.store import ExampleStore

    db = tmp_path / "train.db"
    assert main(["train", "approach-ungrasp", "--episodes", "12", "--seed", "4", "--store", str(db)]) == 0
    captured = capsys.readouterr()
    # stderr is not a terminal here: plain progress lines, no \r redraws
    assert "episodes: 12/12 (100%)" in captured.err and "failures provoked" in captured.err and "\r" not in captured.err
    assert "12 approach-ungrasp episodes" in captured.out
    with ExampleStore(db) as store:
        examples = store.examples("approach-ungrasp")
    assert len(examples) == 12
    counts = {}
    for ex in examples:
        assert ex.window.shape == (15, 6) and ex.trace.shape[1] == 6 and ex.source == "sim"
        assert ex.label in ("normal", "collision", "obstruction")
        assert ex.attributes["behavior"] in ("normal", "failure")
        # the store holds the attributes of the approach-ungrasp domain (Table II); all labels in meta
        assert set(ex.attributes) <= {"behavior", "part_status", "failure_type", "collision_type"}
        assert set(ex.meta["ground_truth"]) >= set(ex.attributes)
        counts[ex.label] = counts.get(ex.label, 0) + 1
    for label, n in counts.items():
        assert f"  {label:<16} {n}" in captured.out
    # each episode is its own transaction: a second run appends, and one seed repeats itself
    assert main(["train", "approach-ungrasp", "--episodes", "12", "--seed", "4", "--store", str(db), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["classes"] == dict(sorted(counts.items()))
    with ExampleStore(db) as store:
        again = store.examples("approach-ungrasp")
    assert len(again) == 24
    assert all(np.array_equal(a.window, b.window) for a, b in zip(again[:12], again[12:]))


def test_train_rejects_bad_arguments(tmp_path, capsys):
    db = tmp_path / "x.db"
    assert main(["train", "screwing", "--episodes", "3", "--store", str(db)]) == 1
    assert "[CT101] unknown operation 'screwing'" in capsys.readouterr().err
    assert main(["train", "transfer", "--episodes", "3", "--provoke", "meteor", "--store", str(db)]) == 1
    assert "[CT102] unknown provocation 'meteor'" in capsys.readouterr().err
    assert main(["train", "transfer", "--episodes", "3", "--provoke", "missing-part", "--store", str(db)]) == 1
    assert "none of --provoke missing-part applies to transfer" in capsys.readouterr().err
    assert not db.exists()


def test_a_killed_train_run_keeps_every_finished_episode(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    from learning.store import ExampleStore

    db = tmp_path / "killed.db"
    proc = subprocess.Popen([sys.executable, "-m", "engine", "train", "approach-ungrasp", "--episodes", "2000",
                             "--seed", "1", "--store", str(db)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        rows = 0
        while time.monotonic() < deadline and rows < 5:
            time.sleep(0.2)
            if db.exists():
                try:
                    with sqlite3.connect(db) as conn:
                        rows = conn.execute("SELECT COUNT(*) FROM examples").fetchone()[0]
                except sqlite3.OperationalError:
                    rows = 0
        assert rows >= 5, "train wrote nothing in 60 s"
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    with ExampleStore(db) as store:
        examples = store.examples()
    assert len(examples) >= 5
    assert [ex.meta["episode"] for ex in examples] == list(range(len(examples)))   # none lost but the one in flight
    assert all(ex.window.shape == (15, 6) for ex in examples)
