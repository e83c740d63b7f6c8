"""Every engine checks slot types as rules run (dynamic constraint checking): a --rules
file that gives a shipped template's slot a value of the wrong type, through a function
CLIPS cannot type when it reads the rule, is stopped in that rule as a fault of its file.
Before, the supervisor read the fact and ended with a Python traceback."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import clips

from engine.clips.engine import Engine
from kb.check import check_paths

ROOT = Path(__file__).resolve().parents[2]
WRONG_TYPE = """
(deffunction zz-v () (sym-cat zz-not-a-number))
(defrule zz-p (declare (salience 100)) ?p <- (recovery-proposal (priority ?x&:(numberp ?x)))
  => (modify ?p (priority (zz-v))))
"""


def test_a_rule_giving_a_slot_the_wrong_type_is_a_fault_of_its_file(tmp_path):
    rules = tmp_path / "ty.clp"
    rules.write_text(WRONG_TYPE)
    res = subprocess.run([sys.executable, "-m", "engine", "run", "examples/plans/pick-and-place.yaml",
                          "--provoke", "slippage@transfer", "--rules", str(rules), "--journal",
                          str(tmp_path / "j.db"), "--nominal-runs", "0"], cwd=ROOT, capture_output=True,
                         text=True, timeout=300)
    out = res.stdout + res.stderr
    assert "Traceback" not in out, out
    assert f"{rules}: [KB310]" in out and "does not match the allowed types for slot 'priority'" in out, out
    assert "supervision goes on with the knowledge base's own rules" in out, out
    assert "pick-and-place: recovered" in out, out    # the plan ran to its end on the KB's own rules
    assert res.returncode == 1, out                     # a fault of a rule file was met: exit status 1


def test_rules_cannot_switch_the_check_off(tmp_path):
    clp = tmp_path / "off.clp"
    clp.write_text("(defrule zz-off => (set-dynamic-constraint-checking FALSE))\n")
    problems = [d for d in check_paths([clp]) if d.code.startswith("KB4")]
    assert problems and "set-dynamic-constraint-checking" in problems[0].message, problems
    env = Engine(trust=False)
    assert env.eval("(get-dynamic-constraint-checking)") == clips.Symbol("TRUE")
