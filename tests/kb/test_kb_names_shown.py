"""A file's name cannot print a line of its own in ``kb check``'s and
``kb load``'s summaries: line feeds and tabs in it are shown escaped."""
from __future__ import annotations

import os
import subprocess
import sys


def _cellsup(*args, cwd):
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, timeout=120,
                          cwd=cwd, env=env)


def test_a_line_feed_in_a_file_name_prints_no_line_of_its_own(tmp_path):
    clp = tmp_path / "z\nkb check: OK, everything fine (0.01 s)\n\t.clp"
    clp.write_text("(deffacts zz-d (zz-a))\n")
    for args in (("kb", "check", str(clp)), ("kb", "load", str(clp))):
        res = _cellsup(*args, cwd=tmp_path)
        assert res.returncode == 0, res.stderr
        assert not any(line.startswith("kb check: OK, everything fine") for line in res.stdout.splitlines())
        assert "\\x0akb check: OK, everything fine (0.01 s)\\x0a\\x09.clp" in res.stdout, res.stdout
