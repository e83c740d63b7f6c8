"""The harness's ``--provoke`` checks: refused before the cell starts, not at the node.

``--provoke object-still@pick`` (a task, not a motion) and ``--provoke
defective-part@transfer`` (a training-only provocation) passed the checks
and stopped the run with RN104/RN105 at that node, after nominal training and
with a journal run left "aborted".
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from cell.sim import SimCell
from cell.sim.faults import PROVOKE_KINDS, Provocation
from engine.plans import load_plan
from engine.supervisor.harness import SUPERVISED_PROVOCATIONS, HarnessError, SimHarness, parse_targets
from kb.loader import load_kb

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"


@pytest.mark.parametrize("arg, code", [("object-still@pick", "RN104"), ("object@grasp", "RN104"),
                                       ("defective-part@transfer", "RN105")])
def test_a_provocation_that_cannot_be_armed_there_is_refused_before_anything_runs(tmp_path, arg, code):
    journal = tmp_path / "j.db"
    r = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--provoke", arg, "--journal", str(journal)],
                       capture_output=True, text=True, timeout=120, cwd=str(tmp_path))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert f"[{code}]" in r.stderr and "nominal training" not in r.stderr and not journal.exists()


def test_the_supervised_kinds_are_those_the_cell_can_arm_for_a_move():
    # The list the check uses agrees with the simulated cell: every kind in it can be armed
    # for a commanded move, every other kind is refused there.
    sim = SimCell(seed=0)
    try:
        for kind in PROVOKE_KINDS:
            sim.reset()
            sim.present_part()
            try:
                sim.arm_for_move(Provocation.make(kind), [0.35, 0.1, 0.3, 0.0], operation="transfer")
                armed = True
            except ValueError:
                armed = False
            sim.clear_provocations()
            assert armed == (kind in SUPERVISED_PROVOCATIONS), kind
    finally:
        sim.close()


def test_motion_targets_still_pass():
    plan = load_plan(PLAN, kb=load_kb())
    assert parse_targets(["object-still@transfer", "slippage@transfer", "wrong-tool@pick"], plan,
                         SimHarness.provoke_kinds(), option="--provoke", node_required=True) == [
        ("object-still", "transfer"), ("slippage", "transfer"), ("wrong-tool", "pick")]
    with pytest.raises(HarnessError):
        parse_targets(["object@ungrasp"], plan, SimHarness.provoke_kinds(), option="--provoke", node_required=True)


def test_a_negative_relearn_after_is_refused(tmp_path):
    r = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--relearn-after", "-1",
                        "--journal", str(tmp_path / "j.db")], capture_output=True, text=True, timeout=120,
                       cwd=str(tmp_path))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith("--relearn-after: [RN106]") and not (tmp_path / "j.db").exists()
