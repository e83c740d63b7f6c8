"""Review of `cellsup demo --out`: where it writes, what it replaces, what it refuses.

A path that is a file, or a folder under a file, gave a FileExistsError /
NotADirectoryError traceback; a folder holding someone's ``learned/`` or
``plots/`` had them deleted (``--out kb`` emptied ``kb/learned``); an earlier
``report.json`` stayed in place when a new run stopped early.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from engine.demo import DEMO_ANSWERS

ROOT = Path(__file__).resolve().parents[2]


def _demo(out: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "engine", "demo", "--episodes", "4", "--nominal-runs", "2",
                           "--out", str(out), *extra], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("make", ["file", "under-a-file"])
def test_out_that_cannot_be_a_folder_is_a_clear_error(tmp_path, make):
    blocker = tmp_path / "blocker"
    blocker.write_text("not a folder")
    out = blocker if make == "file" else blocker / "demo"
    r = _demo(out)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert "[DM101]" in r.stderr and str(out) in r.stderr
    assert blocker.read_text() == "not a folder"


def test_out_holding_someone_elses_learned_rules_is_refused_and_left_alone(tmp_path):
    out = tmp_path / "project"
    (out / "learned").mkdir(parents=True)
    mine = out / "learned" / "learned-transfer.clp"
    mine.write_text(";; my rules\n")
    (out / "notes.txt").write_text("keep")
    r = _demo(out)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "[DM102]" in r.stderr and "learned" in r.stderr
    assert mine.read_text() == ";; my rules\n" and sorted(p.name for p in out.iterdir()) == ["learned", "notes.txt"]


@pytest.mark.slow
def test_out_of_an_earlier_demo_is_renewed_and_every_file_the_report_names_is_there(tmp_path):
    out = tmp_path / "demo"
    (out / "plots").mkdir(parents=True)
    (out / "learned").mkdir()
    (out / "operator-answers.yaml").write_text(DEMO_ANSWERS)
    (out / "report.json").write_text(json.dumps({"seed": 99, "plan": "old", "episodes_per_operation": 1}))
    (out / "plots" / "failure-event-999.png").write_bytes(b"old")
    (out / "learned" / "learned-old-operation.clp").write_text(";; old\n")
    (out / "notes.txt").write_text("keep")
    r = _demo(out, "--seed", "1")
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-3000:]
    report = json.loads((out / "report.json").read_text())
    assert report["seed"] == 1 and report["episodes_per_operation"] == 4
    assert not (out / "plots" / "failure-event-999.png").exists()
    assert not (out / "learned" / "learned-old-operation.clp").exists()
    assert (out / "notes.txt").read_text() == "keep"
    # everything the report and the summary claim was written
    for rel in report["plots"] + report["learned_files"] + [report["journal"]]:
        assert (out / rel).is_file() and (out / rel).stat().st_size > 0, rel
    assert {Path(p).name for p in report["plots"]} == {p.name for p in (out / "plots").iterdir()}
    assert sorted(report["learned_files"]) == sorted(f"learned/{p.name}" for p in (out / "learned").glob("*.clp"))
    for r_ in report["learned"]:
        assert r_["loaded"] and Path(r_["path"]).is_file()
    for key in ("bands", "training_examples", "runs", "timings", "summary"):
        assert report[key], key
    assert isinstance(report["relearned"], list) and isinstance(report["failures"], list)
    assert report["summary"]["runs"] == len(report["runs"])
    assert (out / "operator-answers.yaml").read_text() == DEMO_ANSWERS


def test_an_earlier_report_is_gone_before_the_new_run_starts(tmp_path):
    # If the new run stops early (Ctrl-C, a crash), the old report must not pass for its result.
    from engine.demo import _prepare_out

    out = tmp_path / "demo"
    out.mkdir()
    (out / "operator-answers.yaml").write_text(DEMO_ANSWERS)
    (out / "report.json").write_text("{}")
    _prepare_out(out)
    assert not (out / "report.json").exists() and (out / "plots").is_dir()


@pytest.mark.parametrize("name", ["operator-answers.yaml", "learned"])
def test_a_link_planted_under_a_name_the_demo_writes_is_refused_untouched(tmp_path, name):
    # operator-answers.yaml was written with write_text before anything was removed: a
    # dangling link there created the file it led to (anywhere the user may write),
    # and a link to a file overwrote it; a link named learned/ led the re-learning
    # elsewhere.
    out = tmp_path / "shared"
    out.mkdir()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    target = elsewhere / ("created-by-the-demo.txt" if name.endswith(".yaml") else "")
    (out / name).symlink_to(target, target_is_directory=not name.endswith(".yaml"))
    r = _demo(out)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert r.stderr.strip() == (f"{out / name}: [DM102] --out {out}: {name} is a symbolic link, and the demo "
                                f"writes there; give an empty or new folder")
    assert list(elsewhere.iterdir()) == [] and sorted(p.name for p in out.iterdir()) == [name]
