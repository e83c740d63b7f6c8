"""A recursion whose condition is a literal: ``(and 1 (f))`` always calls
``f`` (anything but the symbol FALSE is true), ``(or FALSE (f))`` too, and
so do the branch of an ``if`` a literal condition takes and the body of a
``while`` on a literal true one. The check took only the first operand of
``and``/``or`` and the condition of ``if``/``while`` as always evaluated, so
such a recursion with no base case passed it and overflowed CLIPS's stack (the
fuzz of the attack files found ``(and 1\\(zz-f) TRUE)``: the ``1\\`` is a symbol).
Now ``KB407``; a condition known only at run time stays a possible base case."""
from __future__ import annotations

import subprocess
import sys

import pytest

from kb.clp import check_clp

RULE = '\n(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (zz-f) (printout t "done" crlf))\n'
BODIES = {"and": "(and 1\\(zz-f) TRUE)", "or": "(or FALSE (zz-f))", "if": "(if TRUE then (zz-f) else 1)",
          "if-else": "(if FALSE then 1 else (zz-f))", "while": "(while TRUE do (zz-f))"}


@pytest.mark.parametrize("kind", sorted(BODIES))
def test_a_recursion_a_literal_condition_always_takes_is_refused(kind):
    diags = check_clp(f"(deffunction zz-f () {BODIES[kind]})" + RULE, "lit.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB407")], diags


def test_raw_clips_dies_of_it(tmp_path):
    """The control: raw CLIPS, in a child, overflows its stack on the first of them."""
    f = tmp_path / "lit.clp"
    f.write_text(f"(deffunction zz-f () {BODIES['and']})" + RULE)
    code = f"import clips\ne = clips.Environment()\ne.load({str(f)!r})\ne.reset()\ne.run()\nprint('ended')"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode < 0 and "ended" not in r.stdout, (r.returncode, r.stdout, r.stderr[-500:])


@pytest.mark.parametrize("body", ["(and ?x (zz-f ?x))", "(or TRUE (zz-f ?x))", "(if FALSE then (zz-f ?x))",
                                  "(if ?x then (zz-f ?x))", "(while FALSE do (zz-f ?x))"])
def test_a_condition_that_may_stop_it_still_passes(body):
    assert check_clp(f"(deffunction zz-f (?x) {body})", "ok.clp") == []
