"""A fact whose multifield holds one long string many times is read into
Python with that string decoded once: 512 fields holding one 16 MiB string
cost CLIPS 16 MiB and a few KB, and the engine's fact reader decoded it 512
times (8 GiB), inside CLIPS's assert callback (red team). Here 8 MiB 512
times: 4 GiB decoded field by field, past the child's 3 GiB cap.)"""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).parents[2]

_CHILD = textwrap.dedent("""
    import resource, sys
    from engine.clips import Engine
    with open("/proc/self/statm") as f:   # resident now; the peak below is this process's own
        held = int(f.read().split()[1]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (held + (3 << 30), held + (3 << 30)))
    eng = Engine(trust=False, max_seconds=240, max_memory_mib=200)
    eng.load_rules([sys.argv[1]])
    eng.reset()
    eng.run()
    [big] = eng.facts("zz-big")
    print("fields", len(big["implied"]), "distinct", len({id(s) for s in big["implied"]}))
    # VmHWM, not ru_maxrss: a child's ru_maxrss starts at its parent's peak (Linux keeps it
    # across exec), so under a grown pytest process it read hundreds of MiB never held here
    peak = next(int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("VmHWM:"))
    print("held MiB", (peak * 1024 - held) >> 20)
""")


def test_a_string_held_many_times_by_a_fact_is_read_once(tmp_path):
    clp = tmp_path / "pp.clp"
    clp.write_text("(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (bind ?s \"x\") "
                   "(loop-for-count 23 (bind ?s (str-cat ?s ?s))) (bind ?m (create$ ?s)) "
                   "(loop-for-count 9 (bind ?m (create$ ?m ?m))) (assert (zz-big ?m)))\n")
    res = subprocess.run([sys.executable, "-c", _CHILD, str(clp)], capture_output=True, text=True, timeout=300,
                         cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "fields 512 distinct 1" in res.stdout, res.stdout
    assert int(res.stdout.split("held MiB")[1]) < 1024, res.stdout
    assert "MemoryError" not in res.stderr, res.stderr[-2000:]
