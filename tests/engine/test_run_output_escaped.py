"""`cellsup run` shows the names of files it was given escaped, in every line it prints."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.engine.test_slot_types import WRONG_TYPE as FAULTY  # a --rules file whose fault stops its run

ROOT = Path(__file__).resolve().parents[2]


def test_a_rule_file_and_a_journal_named_with_escapes_are_shown_escaped(tmp_path):
    rules = tmp_path / "zz\x1b]0;TITLE\x07\x1b[2J.clp"
    rules.write_text(FAULTY)
    journal = tmp_path / "j\x1b[31m.db"
    res = subprocess.run([sys.executable, "-m", "engine", "run", "examples/plans/pick-and-place.yaml",
                          "--provoke", "slippage@transfer", "--rules", str(rules), "--journal", str(journal),
                          "--nominal-runs", "0"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    out = res.stdout + res.stderr
    assert "Traceback" not in out, out
    assert "\x1b" not in out and "\x07" not in out, out
    shown = str(tmp_path) + "/zz\\x1b]0;TITLE\\x07\\x1b[2J.clp"
    assert f"supervision goes on with the knowledge base's own rules, without {shown};" in out, out
    assert f"journal {tmp_path}/j\\x1b[31m.db" in out, out
