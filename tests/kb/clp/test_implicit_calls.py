"""The calls CLIPS makes by itself, followed by the recursion check (``KB407``)
and by what a reset may reach (``KB404``): the text of ``assert-string``, the
``delete`` sent before ``make-instance`` over a name taken, the ``put-``
messages of ``slot-insert$``/``slot-replace$``/``slot-delete$``, a template's
``default-dynamic`` and the functions that evaluate a slot's default.

The attack files of ``tests/kb/attacks/`` show each crashing raw CLIPS and
refused through every command; here the variants around them, what stays
allowed, and ``kb check`` itself surviving a crash of CLIPS while it loads.
"""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from kb.clp import check_clp


def _codes(text: str) -> list[tuple[int, str]]:
    return [(d.line, d.code) for d in check_clp(text, "t.clp")]


def _cellsup(*args: str, cwd) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, timeout=120,
                          cwd=cwd, env=env)


def test_kb_check_survives_a_crash_of_clips_while_it_loads(tmp_path):
    """A file given with --trust (or one whose load differs from its trial) may
    crash CLIPS while ``kb check`` loads it: the check used to die with it, exit
    status 139 and nothing printed; now a guardian reports the fault."""
    clp = tmp_path / "deep.clp"
    clp.write_text("(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
                   "(defglobal ?*zz-x* = (zz-deep 1000000))\n")
    res = _cellsup("kb", "check", "--trust", str(clp), cwd=tmp_path)
    assert res.returncode == 1, (res.returncode, res.stdout, res.stderr)
    assert f"{clp}: [KB310] the rules crashed CLIPS with a segmentation fault during the kb check" in res.stderr
    assert "the check stopped" in res.stderr and "Traceback" not in res.stderr
    # without --trust the static check refuses it before CLIPS sees it
    res = _cellsup("kb", "check", str(clp), cwd=tmp_path)
    assert res.returncode == 1 and f"{clp}:2: [KB404]" in res.stderr, res.stderr


def test_a_good_file_still_checks_ok_through_the_guardian(tmp_path):
    clp = tmp_path / "ok.clp"
    clp.write_text("(deffacts zz-d (zz-a 1))\n(defrule zz-r (zz-a ?x) => (printout t ?x crlf))\n")
    res = _cellsup("kb", "check", str(clp), cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert "kb check: OK" in res.stdout and "1 rules loaded in CLIPS" in res.stdout


def test_the_clock_read_through_assert_string_at_a_reset_is_refused():
    """The round-9 file that made ``kb check`` pass or crash by the clock:
    ``(time)`` read at the reset through the text of an assert-string."""
    text = ("(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
            "(deffunction zz-g (?t) (if (= (mod (integer (* ?t 1000)) 2) 1) then (zz-deep 1000000) else 0))\n"
            "(deffunction zz-f () (assert-string \"(zz-w (zz-g (time)))\") 1)\n"
            "(deffacts zz-d (zz-a (zz-f)))\n")
    diags = check_clp(text, "tm.clp")
    assert [(d.line, d.code) for d in diags] == [(4, "KB404")], diags
    assert "'zz-f'" in diags[0].message and "'time'" in diags[0].message


@pytest.mark.parametrize("head", ["assert-string", "str-assert"])
def test_a_recursion_in_the_text_of_a_fact_string_is_refused(head):
    text = f'(deffunction zz-f () ({head} "(zz-w (zz-g))") 1)\n(deffunction zz-g () (zz-f))\n'
    assert sorted(_codes(text)) == [(1, "KB407"), (2, "KB407")]


def test_a_fact_string_text_with_a_base_case_is_allowed():
    text = ('(deffunction zz-f (?n) (if (> ?n 0) then (assert-string "(zz-w (zz-f 0))")) 1)\n'
            '(defrule zz-r => (zz-f 3))\n')
    assert _codes(text) == []


def test_a_fact_string_nested_deep_in_its_text_is_refused_cleanly():
    """What the check reads out of a string is bounded like the file: no
    Python stack is spent on it, and deep nesting is a diagnostic."""
    inner = "(a " * 300 + ")" * 300
    quoted = inner.replace("\\", "\\\\").replace('"', '\\"')
    text = f'(defrule zz-r => (assert-string "(zz-w {quoted})"))\n'
    diags = check_clp(text, "deep.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")], diags
    assert "nested deeper" in diags[0].message


@pytest.mark.parametrize("call", [
    "(message-duplicate-instance [zz-y] to zz-x)",
    "(make-instance (sym-cat zz- x) of ZZ-C)",
])
def test_every_call_that_replaces_an_instance_sends_delete(call):
    text = (f"(defclass ZZ-C (is-a USER) (slot a))\n"
            f"(defmessage-handler ZZ-C delete before () {call})\n")
    assert _codes(text) == [(2, "KB407")]


def test_an_instance_made_without_a_name_deletes_none():
    """gensym* names a new instance with a name no instance holds: nothing is
    deleted, and a delete handler with a base case stays allowed."""
    from kb.clp.reader import read_forms
    from kb.clp.recursion import named_calls

    assert "message delete" not in named_calls(read_forms("(make-instance of ZZ-C)")[0])
    assert "message delete" in named_calls(read_forms("(make-instance zz-x of ZZ-C)")[0])
    text = ("(defclass ZZ-C (is-a USER) (slot a))\n"
            "(defmessage-handler ZZ-C delete before () (if (eq ?self [zz-y]) then (make-instance zz-y of ZZ-C)))\n")
    assert _codes(text) == []


@pytest.mark.parametrize("edit", ["(slot-insert$ ?self a 1 x)", "(slot-delete$ ?self a 1 1)",
                                  "(slot-replace$ ?self (sym-cat a) 1 1 x)"])
def test_slot_edits_send_the_slots_put_message(edit):
    text = ("(defclass ZZ-C (is-a USER) (multislot a))\n"
            f"(defmessage-handler ZZ-C put-a after ($?v) {edit})\n")
    assert _codes(text) == [(2, "KB407")]


def test_slot_edits_follow_a_slots_override_message():
    text = ("(defclass ZZ-C (is-a USER) (multislot a (override-message zz-set)))\n"
            "(defmessage-handler ZZ-C zz-set ($?v) (slot-insert$ ?self a 1 x))\n")
    assert (2, "KB407") in _codes(text)


def test_direct_slot_edits_send_no_message():
    text = ("(defclass ZZ-C (is-a USER) (multislot a))\n"
            "(defmessage-handler ZZ-C put-a after ($?v) (slot-direct-insert$ a 1 x))\n")
    assert _codes(text) == []


def test_a_template_default_reached_by_a_fact_string():
    text = ("(deffunction zz-f (?f) 1)\n"
            "(deftemplate zz-t (slot a (default-dynamic (zz-f 1))) (slot b))\n"
            '(deffunction zz-f (?f) (str-assert "(zz-t)") 1)\n')
    assert sorted(_codes(text)) == [(1, "KB407"), (2, "KB407")]


def _clips_prints(*constructs: str, call: str) -> str:
    """What raw CLIPS prints while it evaluates ``call`` after ``constructs``."""
    import clips
    env = clips.Environment()
    out = []

    class Capture(clips.LoggingRouter):
        def write(self, name, message):
            out.append(message)
    router = Capture()
    env.add_router(router)
    for c in constructs:
        env.build(c)
    env.eval(call)
    return "".join(out)


@pytest.mark.parametrize("change", ["(modify ?f (b 1))", "(duplicate ?f (b 1))"])
def test_modify_and_duplicate_evaluate_no_template_default(change):
    """They keep the slots' values: a default that modifies or duplicates a fact
    of its own template is no recursion, and is allowed."""
    text = ("(deffunction zz-f () 1)\n"
            "(deftemplate zz-t (slot a (default-dynamic (zz-f))) (slot b))\n"
            f"(deffunction zz-f () (do-for-fact ((?f zz-t)) TRUE {change}) 1)\n"
            f"(deffunction zz-g (?f) {change})\n")
    assert _codes(text) == []
    shown = _clips_prints('(deffunction zz-c () (printout t "EVAL" crlf) 1)',
                          "(deftemplate zz-t (slot a (default-dynamic (zz-c))) (slot b))",
                          f"(deffunction zz-g () (bind ?f (assert (zz-t))) {change})", call="(zz-g)")
    assert shown.count("EVAL") == 1   # the assert's, not the change's


def test_direct_duplicate_instance_sends_no_delete():
    """duplicate-instance over a name taken deletes that instance directly (no
    message), message-duplicate-instance sends it delete."""
    constructs = ("(defclass ZZ-C (is-a USER) (slot a))",
                  '(defmessage-handler ZZ-C delete before () (printout t "DELETE" crlf))')
    assert "DELETE" not in _clips_prints(*constructs, call="(progn (make-instance zz-x of ZZ-C) "
                                         "(make-instance zz-y of ZZ-C) (duplicate-instance [zz-x] to zz-y))")
    assert "DELETE" in _clips_prints(*constructs, call="(progn (make-instance zz-x of ZZ-C) "
                                     "(make-instance zz-y of ZZ-C) (message-duplicate-instance [zz-x] to zz-y))")
    text = ("(defclass ZZ-C (is-a USER) (slot a))\n"
            "(defmessage-handler ZZ-C delete before () (duplicate-instance [zz-y] to zz-x))\n")
    assert _codes(text) == []


def test_a_template_default_that_asserts_another_template_is_allowed():
    text = ("(deftemplate zz-u (slot a))\n"
            "(deffunction zz-f () (assert (zz-u (a 1))) 1)\n"
            "(deftemplate zz-t (slot a (default-dynamic (zz-f))))\n"
            "(defrule zz-r => (assert (zz-t)))\n")
    assert _codes(text) == []


@pytest.mark.parametrize("value", ["(deftemplate-slot-default-value zz-t a)", "(slot-default-value ZZ-C a)"])
def test_reading_a_dynamic_default_while_loading_is_refused(value):
    text = ("(deftemplate zz-t (slot a (default-dynamic 1)))\n"
            "(defclass ZZ-C (is-a USER) (slot a (default-dynamic 1)))\n"
            f"(defglobal ?*zz-x* = {value})\n")
    diags = check_clp(text, "g.clp")
    assert [(d.line, d.code) for d in diags] == [(3, "KB404")], diags
    assert "dynamic default" in diags[0].message


def test_a_default_read_at_a_reset_reaches_what_the_default_calls():
    text = ("(deffunction zz-f () (gensym*))\n"
            "(deftemplate zz-t (slot a (default-dynamic (zz-f))))\n"
            "(deffacts zz-d (zz-v (deftemplate-slot-default-value zz-t a)))\n")
    assert (3, "KB404") in _codes(text)


# -- the other places CLIPS calls user code by itself: each already followed ----------------

@pytest.mark.parametrize("text, refused", [
    # the handlers of one message are one node: call-next-handler / override-next-handler stay inside it
    ("(defclass C (is-a USER))\n(defmessage-handler C zz-m around () (call-next-handler))\n"
     "(defmessage-handler C zz-m () 1)", False),
    ("(defclass C (is-a USER))\n(defmessage-handler C zz-m around () (override-next-handler))\n"
     "(defmessage-handler C zz-m () (send ?self zz-m))", True),
    # the methods of one generic function too (call-next-method)
    ("(defgeneric zz-g)\n(defmethod zz-g ((?x INTEGER)) (call-next-method))\n(defmethod zz-g ((?x NUMBER)) 1)", False),
    ("(defgeneric zz-g)\n(defmethod zz-g ((?x INTEGER)) (call-next-method))\n"
     "(defmethod zz-g ((?x NUMBER)) (zz-g ?x))", True),
    # a method's parameter query runs at each dispatch of its generic function
    ("(defgeneric zz-g)\n(defmethod zz-g ((?x INTEGER (> (zz-g ?x) 0))) 1)", True),
    # a before handler runs with the primary one, at every send of the message
    ("(defclass C (is-a USER))\n(defmessage-handler C zz-m before () (send ?self zz-m))", True),
])
def test_handlers_and_methods_of_one_name_count_as_one(text, refused):
    codes = {code for _, code in _codes(text)}
    assert ("KB407" in codes) == refused, codes


@pytest.mark.parametrize("write, refused", [
    ("(dynamic-put s 1)", False), ("(bind ?self:s 1)", False), ("(send ?self put-s 1)", True),
])
def test_a_put_handler_writing_its_own_slot(write, refused):
    """dynamic-put and a bind of ?self:s write the slot directly (raw CLIPS sends
    no put-s message for them); a send of put-s is a recursion."""
    text = f"(defclass C (is-a USER) (slot s))\n(defmessage-handler C put-s after (?v) {write})\n"
    assert ((2, "KB407") in _codes(text)) == refused
    if not refused:
        shown = _clips_prints("(defclass C (is-a USER) (slot s))",
                              '(defmessage-handler C put-s before ($?v) (printout t "PUT-S" crlf))',
                              f"(defmessage-handler C zz-w () {write})",
                              call="(progn (make-instance zz-c of C) (send [zz-c] zz-w))")
        assert "PUT-S" not in shown


def test_an_assert_in_a_rule_condition_cannot_recurse():
    """A function called in a rule's conditions that asserts a fact those
    conditions match: CLIPS refuses an assert during pattern matching, so the
    pattern network cannot call back into itself."""
    shown = _clips_prints("(defglobal ?*zz-n* = 0)",
                          "(deffunction zz-f () (bind ?*zz-n* (+ ?*zz-n* 1)) (assert (zz-a ?*zz-n*)) 1)",
                          "(defrule zz-r (zz-a ?x) (test (> (zz-f) 0)) => )",
                          call="(zz-f)")
    assert "[FACTMNGR2] Facts may not be asserted during pattern-matching" in shown


@pytest.mark.parametrize("body, refused", [
    ("(and (zz-f) TRUE)", True),            # the first operand is always evaluated
    ("(or (> 1 2) (zz-f))", False),          # the second may not be
    ("(loop-for-count (zz-f) 1)", True),     # the count, or the range, of a loop
    ("(loop-for-count (?i 1 (zz-f)) 1)", True),
    ("(foreach ?x (create$ (zz-f)) 1)", True),   # the list foreach and progn$ walk
    ("(progn$ (?x (zz-f)) 1)", True),
    ("(foreach ?x (create$ 1) (zz-f))", False),  # the actions: the list may be empty
    ("(or (zz-f) TRUE)", True),
    ("(do-for-all-instances ((?x (zz-c))) TRUE 1)", True),   # the class of a query's variable
    ("(do-for-instance ((?x ZZ-C)) (zz-f) 1)", False),        # the query: there may be no instance
])
def test_what_decides_a_condition_or_loop_is_always_evaluated(body, refused):
    text = f"(defclass ZZ-C (is-a USER))\n(deffunction zz-c () (zz-f) ZZ-C)\n(deffunction zz-f () {body})\n"
    assert ((3, "KB407") in _codes(text)) == refused


@pytest.mark.parametrize("target, refused", [
    ("?self", True), ("?me", True),                    # ?self, or an alias of it
    ("(zz-me ?self)", True), ("(instance-address [zz-x])", True),   # what a function returns
    ("?self:next", False), ("(dynamic-get next)", False),          # an instance a slot holds: a linked structure
    ("(if ?self:next then ?self:next else ?self)", True),
])
def test_a_computed_message_is_any_handlers_whatever_the_instance(target, refused):
    text = ("(deffunction zz-me (?x) ?x)\n(defclass ZZ-C (is-a USER) (slot next))\n"
            f"(defmessage-handler ZZ-C zz-m () (bind ?me ?self) (send {target} (sym-cat zz- m)))\n")
    assert ((3, "KB407") in _codes(text)) == refused
