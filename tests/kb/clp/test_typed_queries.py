"""Red team P5 (the check's part): a construct typed at ``kb shell`` (or given to
``Engine.build``) goes into an engine that holds facts and instances already,
so what CLIPS evaluates while it reads the construct (a defglobal's value, a
static slot default, a rule's salience) meets them. A fact or instance set
query there tries every combination of them: four variables over 200 facts
is 1.6 billion tries inside one build, and so are nested ``foreach`` or
``progn$`` over ``(get-fact-list)``. The queries and the multifield loops are
refused wherever CLIPS evaluates code while it loads (``KB404``), as ``while``
and ``loop-for-count`` already were; in rule actions they stay allowed.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import clips
import pytest

from engine.clips import Engine
from kb.clp import check_clp

ROOT = Path(__file__).resolve().parents[3]

FACTS = "(deffacts zz-d (zz-a 1) (zz-a 2) (zz-a 3))\n"
PAIRS = "(defglobal ?*zz* = (length$ (find-all-facts ((?a zz-a) (?b zz-a)) TRUE)))"
TYPED = {
    "defglobal": (PAIRS, "find-all-facts"),
    "slot default": ("(deftemplate zz-t (slot s (default (do-for-all-facts ((?a zz-a) (?b zz-a)) TRUE 1))))",
                     "do-for-all-facts"),
    "salience": ("(defrule zz-r (declare (salience (any-factp ((?a zz-a) (?b zz-a)) (> ?a:implied 9)))) => )",
                 "any-factp"),
    "instances": ("(defglobal ?*zz-i* = (find-all-instances ((?a USER) (?b USER)) TRUE))",
                  "find-all-instances"),
    # red team P15: the same product with the multifield loops over what the engine holds
    "foreach": ("(defglobal ?*zz-f* = (progn (foreach ?a (get-fact-list) (foreach ?b (get-fact-list) (+ 1 1))) 0))",
                "foreach"),
    "progn$ default": ("(deftemplate zz-u (slot s (default (progn$ (?a (get-fact-list)) (+ 1 1)))))", "progn$"),
    "progn$ salience": ("(defrule zz-q (declare (salience (progn$ (?a (get-fact-list)) 1))) => )", "progn$"),
}


def test_raw_clips_evaluates_a_query_over_the_facts_while_it_builds_a_defglobal():
    """The control: CLIPS itself runs the query over every pair of facts there are when it builds the construct."""
    env = clips.Environment()
    env.build(FACTS.strip())
    env.reset()
    env.build(PAIRS)
    assert env.eval("?*zz*") == 18   # 3 x 3 pairs, two facts each
    env.build("(defglobal ?*zz-n* = 0)")
    env.build("(defglobal ?*zz-m* = (progn (foreach ?a (get-fact-list) (foreach ?b (get-fact-list) "
              "(bind ?*zz-n* (+ ?*zz-n* 1)))) ?*zz-n*))")
    assert env.eval("?*zz-m*") == 9  # the nested loops ran over every pair as the construct was built


@pytest.mark.parametrize("where", sorted(TYPED))
def test_a_query_typed_into_a_running_engine_is_refused(tmp_path, where):
    text, name = TYPED[where]
    rules = tmp_path / "facts.clp"
    rules.write_text(FACTS)
    engine = Engine(trust=False, record=False)
    engine.load_rules([rules])
    diags = engine.check_text(text, "<shell>")
    assert [(d.code, d.line) for d in diags][:1] == [("KB404", 1)], diags
    assert {d.code for d in diags} == {"KB404"}, diags
    assert f"unsafe call to '{name}' (loops" in diags[0].message
    # the same text in a file is refused the same way (a file's load has no facts yet,
    # but it is built into the engine in one place as typed text is)
    assert {d.code for d in check_clp(text, "x.clp")} == {"KB404"}


def test_the_queries_stay_allowed_in_rule_actions_and_conditions():
    text = FACTS + ("(defrule zz-r (zz-a ?x&:(any-factp ((?b zz-a)) (> ?b:implied 0)))\n"
                    "  => (printout t (length$ (find-all-facts ((?a zz-a) (?b zz-a)) TRUE)) crlf)\n"
                    "     (foreach ?f (get-fact-list) (progn$ (?g (get-fact-list)) (+ 1 1))))\n")
    assert check_clp(text, "ok.clp") == []


def test_kb_shell_refuses_the_typed_query_and_goes_on(tmp_path):
    rules = tmp_path / "facts.clp"
    rules.write_text(FACTS)
    script = PAIRS + "\n(+ 1 2)\n"
    r = subprocess.run([sys.executable, "-m", "engine", "kb", "shell", str(rules)], input=script,
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "<shell>:1: [KB404] unsafe call to 'find-all-facts'" in r.stdout, r.stdout
    assert "\n3\n" in r.stdout
    assert "Traceback" not in r.stdout + r.stderr
