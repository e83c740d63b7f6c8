"""Wall time of `cellsup kb check` and `cellsup demo`, and the demo's peak memory.

Each command runs as a child process; its wall time and peak resident memory
come from os.wait4 (the child's own rusage). `python -c pass` runs first in the
same way, so the interpreter's start-up cost is there side by side.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time


def _timed(cmd: list[str]) -> tuple[float, float, int]:
    """(wall seconds, peak RSS MiB, exit code) of one child process."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, usage.ru_maxrss / 1024.0, proc.returncode


def _median_wall(cmd: list[str], repeat: int) -> tuple[float, float, int]:
    runs = [_timed(cmd) for _ in range(repeat)]
    rc = max(r[2] for r in runs)
    return statistics.median(r[0] for r in runs), max(r[1] for r in runs), rc


def run(quick: bool = False) -> list[dict]:
    py = sys.executable
    repeat = 3 if quick else 7
    start, _, _ = _median_wall([py, "-c", "pass"], repeat)
    check, check_mem, check_rc = _median_wall([py, "-m", "engine", "kb", "check"], repeat)
    rows = [
        {"figure": "`cellsup kb check` wall time (built-in KB)", "value": check, "unit": "s",
         "baseline_name": "python -c pass", "baseline": start, "ratio": check / start if start else None,
         "target": "< 1 s", "ok": check < 1.0 and check_rc == 0,
         "note": None if check_rc == 0 else f"kb check exited {check_rc}"},
        {"figure": "`cellsup kb check` peak memory", "value": check_mem, "unit": "MiB"},
    ]
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [py, "-m", "engine", "demo", "--out", os.path.join(tmp, "demo")]
        if quick:
            cmd += ["--quick"]
        wall, mem, rc = _timed(cmd)
    rows += [
        {"figure": "`cellsup demo` wall time" + (" (--quick)" if quick else ""), "value": wall, "unit": "s",
         "target": "< 180 s", "ok": wall < 180 and rc == 0,
         "note": None if rc == 0 else f"demo exited {rc}"},
        {"figure": "`cellsup demo` peak memory", "value": mem, "unit": "MiB", "note": "reported, no target"},
    ]
    return rows
