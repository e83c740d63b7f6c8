"""What a person types at ``kb shell`` stays inside the engine's budgets.

The shell runs a few engine commands itself (``(run N)``, ``(reset)``,
``(exit)``): typed with another argument (``(run +1)``, ``(reset x)``) they
reached CLIPS's own command, with no time, memory or firing budget, and a
looping rule hung the session for ever. They are refused now unless written
as the shell takes them. An expression typed at the shell (a KB function
that never ends) has the run's time and memory budgets as well.

Each session runs in a child process with a hard timeout, so that a budget
that fails cannot hang the test suite.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

LOOP = ("(deffacts zz-d (zz-go))\n"
        "(defrule zz-r (zz-go) => (printout t \"start\" crlf) (bind ?i 0) (while TRUE (bind ?i (+ ?i 1))))\n"
        "(deffunction zz-f () (while TRUE (bind ?i 1)) 1)\n")

SESSION = """
import io, sys
from engine.clips import Engine
from engine.clips.shell import Shell
engine = Engine(record=False, max_seconds=1.0)
engine.load_rules([sys.argv[1]])
engine.reset()
out = io.StringIO()
shell = Shell(engine, out=out)
shell.loop(io.StringIO(sys.argv[2] + "\\n(+ 1 2)\\n"))
print(out.getvalue(), end="")
print("errors", shell.errors)
"""


def _session(tmp_path, typed: str) -> str:
    clp = tmp_path / "loop.clp"
    clp.write_text(LOOP)
    res = subprocess.run([sys.executable, "-c", SESSION, str(clp), typed], capture_output=True, text=True,
                         timeout=60, cwd=ROOT)
    assert res.returncode == 0, (res.returncode, res.stdout, res.stderr)
    return res.stdout


@pytest.mark.parametrize("typed, why", [
    ("(run 1.0)", "(run) takes at most one integer"),
    ("(run abc)", "(run) takes at most one integer"),
    ("(run 1 2)", "(run) takes at most one integer"),
    ("(run 0x1)", "(run) takes at most one integer"),
    ("(reset x)", "(reset) takes no argument"),
    ("(clear x)", "(clear) takes no argument"),
    ("(exit 1 2)", "(exit) takes at most one integer"),
])
def test_an_engine_command_with_other_arguments_is_refused_not_run_by_clips(tmp_path, typed, why):
    out = _session(tmp_path, typed)
    assert out.startswith(f"<shell>:1: [KB315] {typed}: refused: {why}"), out
    assert "start" not in out  # the looping rule never started
    assert out.splitlines()[-2:] == ["3", "errors 1"], out  # the shell goes on


@pytest.mark.parametrize("typed", ["(run +1)", "(run 1)", "( run  5 )"])
def test_a_run_the_shell_takes_has_the_engines_time_budget(tmp_path, typed):
    out = _session(tmp_path, typed)
    assert "start" in out and "the run was stopped after 1 s, its time budget: rule 'zz-r'" in out, out
    assert out.splitlines()[-2:] == ["3", "errors 1"], out


def test_a_typed_expression_that_never_ends_is_stopped(tmp_path):
    out = _session(tmp_path, "(zz-f)")
    assert out.startswith("<shell>:1: the expression evaluated was stopped after 1 s, its time budget"), out
    assert out.splitlines()[-2:] == ["3", "errors 1"], out


def test_kb_shell_refuses_a_raw_run_through_the_command(tmp_path):
    clp = tmp_path / "loop.clp"
    clp.write_text(LOOP)
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "shell", str(clp)], input="(run 1.0)\n(+ 1 2)\n",
                         capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 1 and "[KB315] (run 1.0): refused" in res.stdout + res.stderr, res
    assert "3" in res.stdout.splitlines()


def test_a_typed_rule_whose_condition_never_ends_is_stopped(tmp_path):
    """A rule built is matched against the facts already there while CLIPS builds it."""
    clp = tmp_path / "spin.clp"
    clp.write_text("(deffunction zz-spin () (bind ?i 0) (while TRUE (bind ?i (+ ?i 1))) TRUE)\n"
                   "(deffacts zz-d (zz-go))\n")
    res = subprocess.run([sys.executable, "-c", SESSION, str(clp), "(defrule zz-t (zz-go) (test (zz-spin)) => )"],
                         capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 0, (res.returncode, res.stdout, res.stderr)
    assert res.stdout.startswith("<shell>:1: the construct built was stopped after 1 s, its time budget"), res.stdout
    assert res.stdout.splitlines()[-2:] == ["3", "errors 1"], res.stdout
