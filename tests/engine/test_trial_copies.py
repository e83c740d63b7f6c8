"""The load trial reads its copies of the text whatever the umask.

The trial child loads each construct from a copy written into its jail,
then (run as root) drops to user nobody. Written under a umask of 077 the
copies were readable by root only: every construct "failed" in the child,
a trial whose load failed never resets, so it passed, and the engine reset
untried text in its own process (a recursion there killed it). The copies
are written readable (0644) now, and a copy the child cannot open is a
fault of the trial (KB310), never a pass.
"""
from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

DEEP = ("(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))\n"
        "(deffacts zz-d (zz-v (zz-deep 0)))\n")

_LOAD = """
import sys
from engine.clips import ClipsError, Engine
try:
    Engine(trust=False).load_rules([sys.argv[1]])
    print("loaded")
except ClipsError as exc:
    print("refused", exc.diagnostics[0].code, exc.diagnostics[0].message)
"""


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_the_trial_tries_the_text_under_any_umask(tmp_path, umask):
    clp = tmp_path / "deep.clp"
    clp.write_text(DEEP)

    def child():
        os.umask(umask)
        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))

    res = subprocess.run([sys.executable, "-c", _LOAD, str(clp)], capture_output=True, text=True, timeout=120,
                         cwd=ROOT, preexec_fn=child)
    assert res.returncode == 0, (res.returncode, res.stdout, res.stderr[-2000:])
    assert res.stdout.startswith("refused KB310 ") and "segmentation fault" in res.stdout, res.stdout
