"""CLIPS's messages are read in time linear in their length: a long run of
"(" in the echo of a syntax error (inside a rule's comment string) made one
regular expression backtrack for minutes, and the load trial's time budget
answered with a misleading KB310 (red team)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from engine.clips.messages import clips_diagnostics

ROOT = Path(__file__).parents[2]


def _message(echo: str) -> str:
    return f"\n[PRNTUTIL2] x.clp, Line 1: Syntax Error:  Check appropriate syntax for defrule.\n\nERROR:\n{echo}\n"


def test_the_undefined_template_is_named():
    [d] = clips_diagnostics(_message('(defrule zz-r "c" (zz-t ('), "x.clp")
    assert d.code == "KB302" and "pattern on undefined template 'zz-t'" in d.message


def test_a_long_run_of_parentheses_in_the_echo_is_read_at_once():
    # 200,000 of them: some ten minutes before, read at once now (a hang check, in a child)
    code = ("from engine.clips.messages import clips_diagnostics\n"
            "from tests.engine.test_clips_messages import _message\n"
            "[d] = clips_diagnostics(_message('(defrule zz-r \"' + '(' * 200000 + '\" (zz-t ('), 'x.clp')\n"
            "print(d.code, d.message[:40])\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 0 and "KB302 pattern on undefined template 'zz-t'" in res.stdout, res.stderr
