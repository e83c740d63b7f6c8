"""`cellsup demo` end to end with a small episode count: what a new user sees after the README's command."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from engine.clips import Engine
import pytest

from engine.journal import explain_event
from engine.plans import builtin_plan_path
from kb.loader import load_kb

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_demo_end_to_end_small(tmp_path):
    out = tmp_path / "demo"
    r = subprocess.run([sys.executable, "-m", "engine", "demo", "--quick",
                        "--seed", "0", "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    # progress went to stderr as it worked, the summary to stdout
    for stage in ("nominal training", "provoked-error training", "learned approach-ungrasp", "supervised run"):
        assert stage in r.stderr
    assert "cellsup explain --event" in r.stdout

    report = json.loads((out / "report.json").read_text())
    failures = report["failures"]
    real = [f for f in failures if f["outcome"] != "not-confirmed"]
    assert len({f["kind"] for f in real} | {f["family"] for f in real}) >= 3  # failures of different kinds
    for f in real:
        assert f["classification"] and f["classification"][0] in ("deviation detected", "discrete check failed")
        assert f["outcome"] in ("recovered", "escalated")
        assert "recoveries" in f and "explanation" in f
    assert any(f["outcome"] == "recovered" for f in real)
    # tutoring: a failure the rules could not classify well enough went to the (scripted)
    # operator; the answer became an example and the operation was re-learned and hot-loaded
    asked = [f for f in failures if (f.get("operator") or {}).get("classification")]
    assert asked and report["relearned"] and all(x["loaded"] for x in report["relearned"])
    assert {x["operation"] for x in report["relearned"]} <= {f["operation"] for f in asked}
    # the system fault run: escalated to the top, called a system fault, never a collision
    fault = [f for f in real if "system fault" in f["scenario"]]
    assert fault and fault[-1]["family"] == "system-fault" and fault[-1]["outcome"] == "escalated"
    assert not any("collision" in c for c in fault[-1]["classification"])
    # what the learned rules said about the faulty trace was withdrawn: not reported as its attributes
    assert not any(v in ("collision", "fr_collision", "obstruction") for v in (fault[-1]["attributes"] or {}).values())
    # the moving object has passed after a retract and a wait: retried, nobody asked to clear the cell
    moving = [f for f in real if f["scenario"] == "moving object hits the gripper during the transfer"]
    assert moving and moving[0]["outcome"] == "recovered"
    assert [r["strategy"] for r in moving[0]["recoveries"]] == ["retract-wait-retry"]
    # the wrong gripper is found by the tool sensor before the pick, and exchanged: nothing is hit
    tool = [f for f in real if f["scenario"] == "the wrong gripper is on the wrist"]
    assert [f["failure"] for f in tool] == ["wrong-tool-attached"] and tool[0]["kind"] == "precondition"
    assert [r["strategy"] for r in tool[0]["recoveries"]] == ["exchange-tool"] and tool[0]["outcome"] == "recovered"

    # the learned rules: one file per trained operation, loadable by the engine as they are
    learned = sorted((out / "learned").glob("*.clp"))
    assert [p.name for p in learned] == ["learned-approach-grasp.clp", "learned-approach-ungrasp.clp",
                                         "learned-transfer.clp"]
    kb = load_kb()
    assert Engine(kb).check_files(list(kb.rule_files) + learned) == []
    # plots: force profiles against bands, failure traces, the learned taxonomies
    pngs = {p.name for p in (out / "plots").glob("*.png")}
    assert "nominal-bands.png" in pngs and "learned-taxonomy-approach-ungrasp.png" in pngs
    assert any(n.startswith("failure-event-") for n in pngs)
    # and the journal answers why for every failure it reports, with what really happened
    for f in real:
        ex = explain_event(out / "journal.db", f["event"])
        assert ex["diagnosis"] is not None and ex["episode"] == f["episode"]
        assert ex["truth"] is not None and ex["truth"]["event"] is not None
    # the short campaign closes it: its headline figures, scored against the ground truth
    camp = report["campaign"]
    assert camp["runs"] == 4 and set(camp["headline"]) >= {"detection_recall_pct", "cause_top1_pct"}
    assert "campaign of 4 runs" in r.stdout and "detection recall" in r.stdout
    assert (out / "campaign" / "report.json").is_file() and (out / "campaign" / "journal.db").is_file()


def test_packaged_demo_plan_is_the_example_plan():
    for name in ("pick-and-place", "peg-in-hole"):
        assert builtin_plan_path(name).read_text() == (ROOT / "examples" / "plans" / f"{name}.yaml").read_text()
