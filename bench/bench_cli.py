"""Wall time of `cellsup kb check` and `cellsup demo`, and the demo's peak memory.

Each command runs as a child process. Its wall time is taken around it, and its
peak resident memory is the child's own VmHWM, read from /proc/self/status as
the child exits. The rusage of os.wait4 is not used for memory: Linux carries
the parent's peak RSS into the child across exec, so a grown benchmark process
would make every child seem as big as itself. `python -c pass` runs first in
the same way, so the interpreter's start-up cost is there side by side.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time


# Runs the rest of its command line as `python -c CODE ...` or `python -m MODULE
# ...` would, and as the process exits writes its own peak resident memory (kB)
# to the file named by argv[1]. Forked children of the command inherit the
# handler; only the first process writes.
_PEAK_RUNNER = """
import atexit, os, runpy, sys
out, pid = sys.argv[1], os.getpid()
def _peak():
    if os.getpid() == pid:
        with open("/proc/self/status") as f:
            kb = next(line.split()[1] for line in f if line.startswith("VmHWM:"))
        with open(out, "w") as f:
            f.write(kb)
atexit.register(_peak)
mode, target, sys.argv = sys.argv[2], sys.argv[3], [sys.argv[3]] + sys.argv[4:]
if mode == "-c":
    exec(compile(target, "<string>", "exec"), {"__name__": "__main__"})
else:
    runpy.run_module(target, run_name="__main__", alter_sys=True)
"""


def _timed(cmd: list[str]) -> tuple[float, float, int]:
    """(wall seconds, peak RSS MiB, exit code) of one child process.

    `cmd` is `[python, "-c", CODE, ...]` or `[python, "-m", MODULE, ...]`."""
    with tempfile.NamedTemporaryFile("r", suffix=".peak") as peak:
        t0 = time.perf_counter()
        proc = subprocess.run([cmd[0], "-c", _PEAK_RUNNER, peak.name] + cmd[1:],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - t0
        text = peak.read().strip()
    return wall, (int(text) / 1024.0 if text else float("nan")), proc.returncode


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
