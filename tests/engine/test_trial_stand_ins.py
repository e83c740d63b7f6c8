"""The load trial against the engine's registered functions at a reset.

The trial resets the rules in a child where the engine's Python functions are
stand-ins answering nil. Where that nil makes a CLIPS error in a rule's
conditions (``(> nil 0)``), CLIPS stops the trial's reset there: the
deffacts' later facts are never asserted, and what the rules would do with
them is never tried, while the engine's own reset, given the real value, goes
on. Such a set is refused, naming the rule CLIPS named and its file; a
condition that calls the function without an error, and a reset error the
engine makes as well (no stand-in involved), load as before.

Each load runs in a child interpreter under an address-space limit: the
refused set, loaded without the refusal, kills the process that loads it.
"""
from __future__ import annotations

import resource
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

DEEP = "(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
#: a rule whose condition compares the engine's function: nil in the trial is a type error
GATE = "(deffacts zz-d (zz-go) (zz-go2))\n(defrule zz-ra (zz-go) (test (> (zz-py) 0)) => )\n"
#: KB code on the deffacts' later fact: a recursion that overflows CLIPS's C stack
LATER = DEEP + "(defrule zz-rc (zz-go2) (test (> (zz-deep 1000000) -1)) => )\n"

_LOAD = """
import sys
from engine.clips import ClipsError, Engine
e = Engine(trust=sys.argv[1] == "trust")
e.define_function("zz-py", lambda: 1)
try:
    e.load_rules(sys.argv[2:])
except ClipsError as exc:
    for d in exc.diagnostics:
        print("refused", d.path, d.code, d.message)
else:
    e.run()
    print("loaded")
"""


def _limit() -> None:  # in the child: 3 GiB of address space
    resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))


def _load(mode: str, *files: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _LOAD, mode, *map(str, files)], capture_output=True,
                          text=True, timeout=180, cwd=ROOT, preexec_fn=_limit)


def test_a_stand_ins_error_at_the_reset_refuses_the_set_naming_the_rule(tmp_path):
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text(GATE)
    b.write_text(LATER)
    res = _load("check", a, b)
    assert res.returncode == 0, (res.returncode, res.stdout, res.stderr)
    out = res.stdout.split("\n")[0]
    assert out.startswith(f"refused {a} KB310 "), res.stdout
    assert "rule 'zz-ra'" in out and "'zz-py'" in out and "nothing was loaded" in out
    # the control: the engine's own reset, with zz-py answering 1, asserts zz-go2 and the recursion
    # kills the process (what the trial passed before)
    res = _load("trust", a, b)
    assert res.returncode < 0, (res.returncode, res.stdout, res.stderr)


def test_in_one_file_the_rule_is_named_too(tmp_path):
    c = tmp_path / "c.clp"
    c.write_text(LATER + GATE.replace("(zz-go2))", "(zz-go2) (zz-go3))"))
    res = _load("check", c)
    assert res.stdout.startswith(f"refused {c} KB310 ") and "rule 'zz-ra'" in res.stdout, res.stdout + res.stderr


def test_an_engine_function_without_an_error_still_loads_and_runs_with_its_value(tmp_path):
    a = tmp_path / "ok.clp"
    a.write_text("(deffacts zz-d (zz-go))\n"
                 "(defrule zz-ok (zz-go) (test (and (integerp (zz-py)) (> (zz-py) 0))) =>"
                 " (assert (zz-saw (zz-py))))\n"
                 "(defrule zz-show (zz-saw ?v) => (printout t \"saw \" ?v crlf))\n")
    code = ("from engine.clips import Engine\n"
            f"e = Engine(trust=False); e.define_function('zz-py', lambda: 1); e.load_rules([{str(a)!r}])\n"
            "e.run(); print([f['__template'] for f in e.facts() if f['__template'] == 'zz-saw'])\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=180, cwd=ROOT,
                         preexec_fn=_limit)
    assert res.returncode == 0 and res.stdout.strip() == "['zz-saw']", (res.stdout, res.stderr)


def test_a_reset_error_the_engine_makes_too_is_no_refusal(tmp_path):
    """No stand-in answered: the trial's reset is the engine's, error and all."""
    a = tmp_path / "same.clp"
    a.write_text("(deffacts zz-d (zz-a abc) (zz-go2))\n(defrule zz-bad (zz-a ?x) (test (> ?x 0)) => )\n")
    res = _load("check", a)
    assert res.returncode == 0 and res.stdout.startswith("loaded"), (res.stdout, res.stderr)
