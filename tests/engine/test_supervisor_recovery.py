"""Recovery across the plan hierarchy, through the CLI on the simulated cell: a strategy
whose supervised sub-plan failed below is not tried again by the node above."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

PLAN = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"


def test_a_strategy_that_failed_below_is_not_retried_above(tmp_path):
    # A large stopped object in the approach to the jig: the part moves in the fingers, the
    # regrasp of Fig. 3 runs and (the simulated cell does not calibrate) cannot grasp the part
    # again in the positioning device. The place above must not start the same regrasp, whose
    # first step would carry a part the gripper no longer holds.
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--provoke",
                          "object-still@approach-ungrasp", "--nominal-runs", "6", "--journal",
                          str(tmp_path / "j.db"), "--json"], capture_output=True, text=True, timeout=180,
                         cwd=tmp_path, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    assert res.returncode == 0, res.stderr[-2000:]
    report = json.loads(res.stdout)
    failed_below = [(f, r) for f in report["failures"] for r in f["recoveries"]
                    if r.get("outcome") == "sub-plan failed"]
    assert failed_below, "the scenario no longer makes a sub-plan fail: pick another"
    for f, r in failed_below:
        later = f["recoveries"][f["recoveries"].index(r) + 1:]
        assert r["strategy"] not in [x.get("strategy") for x in later], f["recoveries"]
