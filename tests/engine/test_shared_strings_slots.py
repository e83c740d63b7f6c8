"""A fact holding one long string in many slots, or in a short multifield, is
read into Python with the string decoded once per read, as a long
multifield's fields already were: 64 slots holding one 16 MiB string cost
CLIPS 16 MiB, and the engine's fact reader decoded it 64 times (1 GiB, 11x a
100 MiB memory budget, which weighs what CLIPS holds and never saw it). Here
an 8 MiB string in 64 slots (512 MiB decoded slot by slot) and in a
multifield of 16 fields (128 MiB), each in a child process that reads its own
peak memory."""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]

def _child(body: str) -> str:
    """A child's code: ``body`` run under a 3 GiB cap above what it holds, then the peak it held
    (VmHWM, its own: ru_maxrss starts at the parent's peak)."""
    return "\n".join([
        "import resource, sys",
        "from engine.clips import Engine",
        "from engine.errors import BudgetError",
        "with open('/proc/self/statm') as f:",
        "    held = int(f.read().split()[1]) * resource.getpagesize()",
        "resource.setrlimit(resource.RLIMIT_AS, (held + (3 << 30), held + (3 << 30)))",
        textwrap.dedent(body),
        "peak = next(int(line.split()[1]) for line in open('/proc/self/status') if line.startswith('VmHWM:'))",
        "print('held MiB', (peak * 1024 - held) >> 20)"])


_CHILD = _child("""
    eng = Engine(trust=False, max_seconds=240, max_memory_mib=100)
    eng.load_rules([sys.argv[1]])
    eng.run()
    [big] = eng.facts(sys.argv[2])
    values = [v for k, v in big.items() if not k.startswith("__")]
    values = values[0] if sys.argv[2] == "zz-big" else values
    print("values", len(values), "distinct", len({id(s) for s in values}))
""")

def _held(code: str, clp: Path, text: str, *args: str) -> tuple[str, int]:
    """Run ``code`` in a child on the rule file ``clp`` holding ``text``: its output, and the MiB it held."""
    clp.write_text(text)
    res = subprocess.run([sys.executable, "-c", code, str(clp), *args], capture_output=True, text=True,
                         timeout=300, cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    return res.stdout, int(res.stdout.split("held MiB")[1])


MANY = ("(deffacts zz-d (zz-go))\n"
        "(defrule zz-mk (zz-go) => (bind ?s \"x\") (loop-for-count 24 (bind ?s (str-cat ?s ?s)))"
        " (assert (zz-s ?s)) (assert (zz-n 0)))\n"
        "(defrule zz-loop (zz-s ?s) ?c <- (zz-n ?n&:(< ?n 60)) =>"
        " (retract ?c) (assert (zz-n (+ ?n 1))) (assert (zz-k ?n ?s)))\n")
RUNS = ("(defrule zz-mk (zz-go ?i) => (bind ?s \"x\") (loop-for-count 24 (bind ?s (str-cat ?s ?s)))\n"
        "  (assert (zz-k ?i 1 ?s)) (assert (zz-k ?i 2 ?s)) (assert (zz-k ?i 3 ?s)) (assert (zz-k ?i 4 ?s)))\n")
_STRING = "(bind ?s \"x\") (loop-for-count 23 (bind ?s (str-cat ?s ?s)))"   # 8 MiB


@pytest.mark.parametrize("template, rules", [
    ("zz-t", "(deftemplate zz-t " + " ".join(f"(slot s{i})" for i in range(64)) + ")\n"
             "(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => " + _STRING + " (assert (zz-t "
             + " ".join(f"(s{i} ?s)" for i in range(64)) + ")))\n"),
    ("zz-big", "(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => " + _STRING + " (assert (zz-big "
               + " ".join(["?s"] * 16) + ")))\n"),
])
def test_a_string_held_in_many_slots_or_a_short_multifield_is_read_once(tmp_path, template, rules):
    out, held = _held(_CHILD, tmp_path / "slots.clp", rules, template)
    n = 64 if template == "zz-t" else 16
    assert f"values {n} distinct 1" in out and held < 100, out


_MANY = _child("""
    eng = Engine(trust=False, max_seconds=240, max_memory_mib=100)
    eng.load_rules([sys.argv[1]])
    try:
        print("ran", eng.run())
    except BudgetError as exc:
        print("stopped:", exc)
""")


def test_many_facts_sharing_one_long_string_are_weighed_against_the_memory_budget(tmp_path):
    """CLIPS holds the 16 MiB string once; each of 60 facts holding it is read into
    Python with a copy of its own, kept by the firing records and the fact list
    (1 GB against a 100 MiB budget, and the run ended well). A long text is one
    Python object now, and the budget weighs the process's resident memory as
    well as CLIPS's own."""
    out, held = _held(_MANY, tmp_path / "many.clp", MANY)
    # the facts share one Python string now, and past the budget the run would be stopped
    assert "ran 61" in out or "stopped: the run was stopped when it had taken more than 100 MiB" in out, out
    assert held < 400, out


_RUNS = _child("""
    eng = Engine(trust=False, max_seconds=60, max_memory_mib=100)
    eng.load_rules([sys.argv[1]])
    for i in range(14):
        eng.eval(f"(assert (zz-go {i}))")
        eng.run()
    print("firings", len(eng.firings))
""")


def test_runs_that_each_stay_under_the_budget_do_not_pile_up_copies(tmp_path):
    """Each run asserts four facts holding one 16 MiB string, under its budget, and the
    firing records of every run stay: 14 runs held 931 MiB of copies of one string. A
    long text decoded is one Python object for the whole process now."""
    out, held = _held(_RUNS, tmp_path / "multi.clp", RUNS)
    assert "firings 14" in out and held < 300, out
