"""What rules print is held with bounded memory: only the last lines are kept,
and the older ones are never made into Python strings (a rule printing 24 MB of
short lines once took 760 MB of the supervising process)."""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# 2**23 lines of "ab": 24 MB printed by one firing
_RULES = ('(defrule zz-r (zz-go) => (bind ?s "ab' + "\n" + '") (loop-for-count 23 (bind ?s (str-cat ?s ?s)))'
          ' (printout t ?s "last line" crlf))\n')

_CHILD = textwrap.dedent("""
    import resource, sys
    from engine.clips import Engine
    with open("/proc/self/statm") as f:
        held = int(f.read().split()[0]) * resource.getpagesize()
    eng = Engine(trust=False)
    eng.load_rules([sys.argv[1]])
    # room for what CLIPS itself holds (the doubled strings), not for a Python string per line
    resource.setrlimit(resource.RLIMIT_AS, (held + (400 << 20), held + (400 << 20)))
    eng.assert_string("(zz-go)")
    eng.run()
    lines = eng.take_output().splitlines()
    print(len(lines), lines[-1], lines[-2])
""")


def test_a_rule_printing_millions_of_lines_keeps_the_last_ones_in_bounded_memory(tmp_path):
    clp = tmp_path / "zz.clp"
    clp.write_text(_RULES)
    res = subprocess.run([sys.executable, "-c", _CHILD, str(clp)], capture_output=True, text=True, timeout=120,
                         cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    count, *last = res.stdout.split()
    assert int(count) == 2000
    assert last == ["last", "line", "ab"]
