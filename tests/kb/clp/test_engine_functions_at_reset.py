"""The engine's registered functions in what a reset evaluates (``KB404``).

The load trial resets the text in a child where the engine's Python functions
are stand-ins answering nil. A rule's conditions may call one, but not when
any of them runs the KB's own code, nor in a ``=`` constraint, whose value is
bound: the stand-in's answer makes the trial match other facts than the
engine's reset (a ``not`` CE turns "more" into "fewer"), and the KB's code,
given values the trial never gave it, may take another branch (a deep
recursion, a long loop) and crash the engine's own reset after the trial
passed.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from kb.clp import check_clp

DEEP = ("(deffunction zz-c (?a ?b) (> ?a ?b))\n"
        "(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
        "(deffunction zz-g (?v) (if (neq ?v nil) then (zz-deep 1000000) else 0))\n")
ROOT = Path(__file__).parents[3]


def _codes(text: str) -> list[tuple[int, str]]:
    return [(d.line, d.code) for d in check_clp(text, "e.clp", allowed=frozenset({"zz-py"}))]


@pytest.mark.parametrize("rule", [
    "(defrule zz-r (zz-go) (test (> (zz-g (zz-py)) -1)) => )",              # into a KB function
    "(deffunction zz-h () (zz-g (zz-py)))\n(defrule zz-r (zz-go) (test (> (zz-h) -1)) => )",  # through one
    "(defrule zz-r (zz-a ?x&=(zz-py)) (test (> (zz-g ?x) -1)) => )",        # bound by a '=' constraint
    "(defrule zz-r (zz-go) (test (progn$ (?v (create$ (zz-py))) (zz-g ?v))) => )",  # by a variable
    # in another condition of the rule: the stand-in's nil makes the 'not' fail in the trial, the
    # real FALSE lets it hold, and the KB's function runs on a match the trial never saw
    "(defrule zz-r (zz-a ?x) (not (zz-a ?y&:(zz-py))) (test (zz-g ?x)) => )",
    "(defrule zz-r (zz-a ?x&:(> (zz-py) 0)) (test (> (zz-g ?x) -1)) => )",
    # it only decides whether the next condition runs at all
    "(defrule zz-r (zz-go) (test (neq (zz-py) nil)) (test (> (zz-deep 1000000) -1)) => )",
    # written into a non-reactive slot by one rule's condition, read back by another rule's
    "(defclass ZZ-C (is-a USER) (slot a (pattern-match non-reactive)))\n(definstances zz-i (zz-o of ZZ-C (a nil)))\n"
    "(defrule zz-ra (zz-go) (test (progn (modify-instance [zz-o] (a (zz-py))) TRUE)) => )\n"
    "(defrule zz-rb (zz-go) (test (> (zz-g (send [zz-o] get-a)) -1)) => )",
    # ... or into the engine's error flag, read back by another rule's condition
    "(defrule zz-ra (zz-go) (test (progn (set-error (zz-py)) TRUE)) => )\n"
    "(defrule zz-rb (zz-go) (test (> (zz-g (get-error)) -1)) => )",
    "(defrule zz-r (zz-go) (test (> (zz-g 0) (zz-py))) => )",                # beside the KB's code
    "(defrule zz-r (zz-a ?x&:(> (length$ (sort zz-c (zz-py) 1)) 0)) => )",   # a comparison CLIPS calls
    "(defclass C (is-a USER))\n(defmessage-handler C zz-m (?v) (zz-g ?v))\n"
    "(defrule zz-r (object (is-a C) (name ?o)) (test (send ?o zz-m (zz-py))) => )",  # a message's handler
])
def test_an_engine_functions_value_may_not_reach_the_kbs_code_at_a_reset(rule):
    text = DEEP + "(deffacts zz-d (zz-go) (zz-a 1))\n" + rule + "\n"
    codes = _codes(text)
    assert codes and all(code == "KB404" for _, code in codes), codes


@pytest.mark.parametrize("rule", [
    "(defrule zz-r (zz-a ?x&:(zz-py ?x)) => )",
    "(defrule zz-r (zz-a ?x) (test (> (zz-py) ?x)) => )",
    "(defrule zz-r (zz-a ?x) (not (zz-b ?x&:(zz-py ?x))) => )",
])
def test_an_engine_function_called_by_a_condition_itself_stays_allowed(rule):
    assert _codes(DEEP + "(deffacts zz-d (zz-a 1))\n" + rule + "\n") == []


def test_the_refused_file_crashes_the_engine_that_trusts_it(tmp_path):
    """The control: loaded with trust (no check), the engine's own reset, where
    zz-py answers 1, takes the deep branch and the process dies; refused, the
    same file never reaches CLIPS."""
    clp = tmp_path / "eng.clp"
    clp.write_text(DEEP + "(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) (test (> (zz-g (zz-py)) -1)) => )\n")
    code = ("import sys\nfrom engine.clips import Engine, ClipsError\n"
            "e = Engine(trust=sys.argv[2] == 'trust'); e.define_function('zz-py', lambda: 1)\n"
            "try:\n    e.load_rules([sys.argv[1]]); print('loaded')\n"
            "except ClipsError as exc:\n    print('refused', exc.diagnostics[0].code)\n")
    run = [sys.executable, "-c", code, str(clp)]
    res = subprocess.run(run + ["trust"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert res.returncode < 0, (res.returncode, res.stdout, res.stderr)
    res = subprocess.run(run + ["check"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert res.returncode == 0 and res.stdout.split() == ["refused", "KB404"], (res.stdout, res.stderr)


def test_a_global_bound_in_a_rule_condition_is_refused(tmp_path):
    """CLIPS cannot change a global while it matches patterns: binding one in
    a test CE or a constraint ends the process with a system error."""
    text = ("(defglobal ?*zz-g* = nil)\n(deffacts zz-d (zz-go))\n"
            "(defrule zz-a (zz-go) => (assert (zz-x)))\n"
            "(defrule zz-r (zz-x) (test (progn (bind ?*zz-g* 1) TRUE)) => )\n"
            "(defrule zz-s (zz-x ?v&:(progn (bind ?*zz-g* ?v) TRUE)) => )\n")
    diags = check_clp(text, "g.clp")
    assert [(d.line, d.code) for d in diags] == [(4, "KB401"), (5, "KB401")], diags
    assert all("'?*zz-g*'" in d.message for d in diags)
    # a deffunction the condition calls may bind it, and a local variable may be bound there
    assert check_clp("(defglobal ?*zz-g* = nil)\n(deffunction zz-b (?v) (bind ?*zz-g* ?v) TRUE)\n"
                     "(defrule zz-r (zz-x ?v&:(zz-b ?v)) (test (progn (bind ?l 1) TRUE)) => )\n", "ok.clp") == []
    # the control: raw CLIPS ends the process
    clp = tmp_path / "g.clp"
    clp.write_text(text)
    code = f"import clips; e = clips.Environment(); e.load({str(clp)!r}); e.reset(); e.run(); print('survived')"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0 and "survived" not in res.stdout
    assert "EVALUATN3" in res.stdout + res.stderr
