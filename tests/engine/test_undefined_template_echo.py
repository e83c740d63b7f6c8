"""The name of an undefined template is read from the end of CLIPS's echo in
linear time, with the answers the earlier regular expression gave."""
from __future__ import annotations

import random
import re
import subprocess
import sys
from pathlib import Path

from engine.clips.messages import _undefined_template

ROOT = Path(__file__).resolve().parents[2]


def _by_search(echo: str) -> str | None:
    # the reading it replaces: unanchored, quadratic over a long run of '('
    m = re.search(r"\((\S+) \($", echo)
    return m.group(1) if m else None


def test_same_answers_as_the_search_on_generated_echoes():
    rng = random.Random(7)
    echoes = ["(defrule r (zz-t (", "x  (", "(( (", "a(b (", "(a\t(b (", "( (", "x\u00a0(y ("]
    echoes += ["".join(rng.choice("( a\tb)-") for _ in range(rng.randint(0, 14))) + rng.choice([" (", "(", "  (", ""])
               for _ in range(20000)]
    for echo in echoes:
        assert _undefined_template(echo) == _by_search(echo), echo


def test_a_long_run_of_parentheses_in_a_comment_is_told_quickly(tmp_path):
    # 60,000 '(' in a rule's comment: the search took 53 s, and the trial's time budget
    # then reported a misleading KB310 instead of the undefined template (a hang guard)
    p = tmp_path / "e1.clp"
    p.write_text('(defrule zz-r "' + "(" * 60000 + '" (zz-t (a 1)) => )\n')
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(p)], cwd=ROOT, capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 1
    assert "[KB302] pattern on undefined template 'zz-t'" in res.stderr, res.stderr[-2000:]
