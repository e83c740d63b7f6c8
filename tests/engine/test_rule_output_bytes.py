"""Rule output is kept bounded in bytes, not only in lines: a rule printing the
same 64 KiB string, with no line feed, at each of 20,000 firings had the
engine hold 2.5 GB of output (25 times its memory budget), and 2,000 lines of
1 MiB each were 2 GB (red team). A line is kept up to 4,096 characters and
says how much of it was cut."""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]

_CHILD = textwrap.dedent("""
    import resource, sys
    from engine.clips import Engine
    with open("/proc/self/statm") as f:   # resident now; the peak below is this process's own
        held = int(f.read().split()[1]) * resource.getpagesize()
    eng = Engine(trust=False, max_seconds=60, max_memory_mib=100, record=sys.argv[2] == "1")
    eng.load_rules([sys.argv[1]])
    eng.reset()
    n = eng.run()
    out = eng.take_output()
    print("fired", n, "kept", len(out))
    print("tail", repr(out[-80:]))
    # VmHWM, not ru_maxrss: a child's ru_maxrss starts at its parent's peak (Linux keeps it
    # across exec), so under a grown pytest process it read hundreds of MiB never held here
    peak = next(int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("VmHWM:"))
    print("held MiB", (peak * 1024 - held) >> 20)
""")


@pytest.mark.parametrize("ending", ["", " crlf"], ids=["no line feed", "line feeds"])
@pytest.mark.parametrize("record", ["0", "1"], ids=["plain", "recorded"])
def test_output_of_many_firings_is_kept_bounded_in_bytes(ending, record, tmp_path):
    clp = tmp_path / "nl.clp"
    clp.write_text("(defglobal ?*s* = \"\")\n(deffacts zz-d (zz-n 0))\n"
                   "(defrule zz-init (zz-n 0) => (bind ?s \"a\") (loop-for-count 16 (bind ?s (str-cat ?s ?s))) "
                   "(bind ?*s* ?s))\n"
                   "(defrule zz-r ?f <- (zz-n ?i&:(< ?i 4000)) => (retract ?f) (printout t ?*s*" + ending + ") "
                   "(assert (zz-n (+ ?i 1))))\n")
    res = subprocess.run([sys.executable, "-c", _CHILD, str(clp), record], capture_output=True, text=True,
                         timeout=300, cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "fired 4001" in res.stdout, res.stdout
    kept = int(res.stdout.split("kept ")[1].split()[0])
    assert kept < 2000 * 4200, res.stdout          # 4,000 x 64 KiB = 250 MiB printed
    assert "more characters of this line cut]" in res.stdout, res.stdout
    assert int(res.stdout.split("held MiB")[1]) < 120, res.stdout


def test_short_output_is_kept_whole():
    from engine.clips.messages import Capture
    cap = Capture()
    cap.write("stdout", "a")
    cap.write("stdout", "b\nc\n")
    cap.write("stdout", "x" * 4096 + "\n")
    cap.write("stdout", "y" * 4097 + "\n")
    assert cap.take() == "ab\nc\n" + "x" * 4096 + "\n" + "y" * 4096 + " [... 1 more characters of this line cut]\n"
