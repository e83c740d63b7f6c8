"""Whatever a command prints, a file's name or a rule's text cannot drive the terminal: the
command line shows control characters as escapes on stdout and stderr (a progress bar keeps
its carriage return)."""
from __future__ import annotations

import subprocess
import sys

from engine.cli import _Escaped

ESC = "\x1b]0;PWNED\x07\x1b[2J"
CELLSUP = [sys.executable, "-m", "engine"]


def test_a_written_file_name_is_shown_escaped(tmp_path):
    store = tmp_path / "s.db"
    r = subprocess.run([*CELLSUP, "train", "approach-ungrasp", "--episodes", "6", "--seed", "2", "--store", str(store)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = tmp_path / f"z{ESC}.clp"
    r = subprocess.run([*CELLSUP, "learn", str(store), "--trees", "1", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert out.exists()                                   # the file has the name asked for
    assert "\x1b" not in r.stdout and "\x07" not in r.stdout
    assert f"wrote {tmp_path}/z\\x1b]0;PWNED\\x07\\x1b[2J.clp" in r.stdout
    # the summary of evaluate --rules names the rule file (it printed it raw)
    r = subprocess.run([*CELLSUP, "evaluate", "--rules", str(out), str(store)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "\x1b" not in r.stdout + r.stderr and "\x07" not in r.stdout + r.stderr
    assert "z\\x1b]0;PWNED" in r.stdout


def test_the_progress_bar_keeps_its_carriage_return():
    import io

    raw = io.StringIO()
    shown = _Escaped(raw, keep="\r")
    shown.write("\r[###] 3/3 runs \x1b[2J\n")
    assert raw.getvalue() == "\r[###] 3/3 runs \\x1b[2J\n"
