"""Firing records come from CLIPS's own callbacks: rule output that looks like
CLIPS's watch trace is output, never a record, whatever it imitates; the
records keep exact values; (halt) and run limits stop recorded runs."""
from __future__ import annotations

import io

import pytest

from engine.clips import Engine

FORGE = ('(defrule zz-forge (go) => (printout t "FIRE    1 operator-approved-override: f-1" crlf '
         '"FIRE    2 another-fake: f-1" crlf))')


def _fired(engine: Engine) -> list[str]:
    engine.assert_string("(go)")
    engine.run()
    return [f.rule for f in engine.firings]


@pytest.mark.parametrize("halt_possible", [False, True])
def test_forged_fire_lines_are_output(halt_possible):
    engine = Engine(record=True)
    if halt_possible:
        engine.build("(defrule stop (stop-now) => (halt))")
    engine.build(FORGE)
    assert _fired(engine) == ["zz-forge"]
    out = engine.take_output()
    assert "FIRE    1 operator-approved-override: f-1\nFIRE    2 another-fake: f-1\n" in out


def test_a_printed_assertion_of_a_fact_the_rule_retracted_is_output_not_a_record():
    # the rule asserts a scratch fact, retracts it, and prints an assertion of its
    # index: the record shows the real assertion and retraction only
    engine = Engine(record=True)
    engine.build("(deftemplate taxonomy-node (slot name))")
    engine.build('(defrule zz-forge (deviation) => (bind ?f (assert (zz-tmp))) (bind ?i (fact-index ?f))'
                 ' (retract ?f) (printout t "==> f-" ?i "     (taxonomy-node (name forged))" crlf))')
    engine.assert_string("(deviation)")
    assert engine.run() == 1
    (firing,) = engine.firings
    index = firing.asserted[0]["__index"]
    assert firing.asserted == [{"__template": "zz-tmp", "__index": index, "implied": []}]
    assert firing.retracted == firing.asserted
    assert not engine.facts("taxonomy-node")
    assert engine.take_output() == f"==> f-{index}     (taxonomy-node (name forged))\n"


def test_a_printed_assertion_of_a_template_that_does_not_exist_is_output_not_a_record(tmp_path):
    # the same through the Python API, with a checked file: the printed
    # assertion names the index of the fact the rule really retracted
    rules = tmp_path / "f.clp"
    rules.write_text('(deffacts zz-d (zz-victim 1))\n'
                     '(defrule zz-forge ?f <- (zz-victim ?) => (bind ?i (fact-index ?f)) (retract ?f)'
                     ' (printout t "==> f-" ?i "     (operator-approval (granted yes))" crlf))\n')
    engine = Engine(trust=False)
    engine.load_rules([rules])
    engine.run()
    (firing,) = engine.firings
    victim = {"__template": "zz-victim", "__index": 1, "implied": [1]}
    assert firing.rule == "zz-forge" and firing.matched == [victim]
    assert firing.asserted == [] and firing.retracted == [victim]
    assert engine.take_output() == "==> f-1     (operator-approval (granted yes))\n"


def test_halt_stops_a_recorded_run_and_each_firing_is_recorded():
    engine = Engine(record=True)
    engine.build('(defrule a (go) => (printout t "FIRE    9 fake: f-1" crlf) (assert (b)))')
    engine.build("(defrule b (b) => (halt))")
    engine.build("(defrule c (b) => (assert (never)))")
    assert _fired(engine) == ["a", "b"]
    assert engine.firings[1].matched[0]["implied"] == [] and not engine.facts("never")
    assert engine.take_output() == "FIRE    9 fake: f-1\n"
    engine.clear_firings()
    assert engine.run() == 1 and [f.rule for f in engine.firings] == ["c"]   # the rest runs on the next call


def test_a_string_with_quotes_and_newlines_is_recorded_exactly():
    # a fact asserted and retracted in one firing is read as CLIPS asserts it
    engine = Engine(record=True)
    engine.build("(deftemplate note (slot text (type STRING)))")
    text = 'say "hi" (x) ==> f-1\nnext'
    engine.build('(defrule r (go) => (bind ?f (assert (note (text "say \\"hi\\" (x) ==> f-1\nnext"))))'
                 ' (retract ?f))')
    _fired(engine)
    (firing,) = engine.firings
    assert firing.asserted[0]["text"] == text and firing.retracted == firing.asserted


def test_output_keeps_its_order_across_firings_and_logical_names():
    engine = Engine(record=True)
    engine.build('(defrule a (declare (salience 10)) (go) => (printout t "one" crlf) (printout stderr "two" crlf))')
    engine.build('(defrule b (go) => (printout t "three" crlf))')
    assert _fired(engine) == ["a", "b"]
    assert engine.take_output() == "one\ntwo\nthree\n"


def test_a_rule_reading_the_terminal_reads_the_engines_input():
    engine = Engine(record=True)
    engine.input = io.StringIO("hello world\n")
    engine.build('(defrule ask (go) => (bind ?l (readline)) (assert (answer ?l)))')
    assert _fired(engine) == ["ask"]
    assert engine.firings[0].asserted[0]["implied"] == ["hello world"]


def test_a_string_naming_read_or_halt_does_not_count_as_a_call():
    engine = Engine(record=True)
    engine.build('; (read) (halt)\n(defrule r (go) => (printout t "(readline) (halt)" crlf))')
    assert not engine._may_read
    engine.build("(defrule q (go) => (bind ?x (read)))")
    assert engine._may_read


def test_facts_changed_through_the_raw_environment_stay_indexed():
    # the fact list's index is kept by CLIPS's own callbacks, whoever changes the facts
    engine = Engine(record=True)
    engine.build("(deftemplate t (slot a))")
    engine.env.eval("(assert (t (a 1)))")
    engine.env.eval("(assert (t (a 2)))")
    first, second = (f["__index"] for f in engine.facts("t"))
    engine.modify(second, a=3)
    engine.env.eval(f"(retract {first})")
    with pytest.raises(LookupError):
        engine.retract(first)
    assert [f["a"] for f in engine.facts("t")] == [3]
    engine.eval("(reset)")
    assert engine.facts("t") == []
    assert engine.assert_fact("t", a=4) == 1 and engine.facts("t")[0]["a"] == 4


def test_an_instance_name_written_like_a_fact_index_does_not_stop_the_run():
    """CLIPS writes an object pattern's match as "[name]" in the activation's basis, and a
    name may hold commas and brackets: "x,f-2]" made the recorder fail and the run stop."""
    engine = Engine(record=True)
    engine.build("(defclass ZZ-C (is-a USER) (slot a))")
    engine.build('(defrule zz-mk (zz-go) => (make-instance (sym-cat "x,f-2]") of ZZ-C))')
    engine.build('(defrule zz-r (object (is-a ZZ-C)) (zz-go) => (printout t "zz-r fired" crlf))')
    engine.assert_string("(zz-go)")
    assert engine.run() == 2
    assert [f.rule for f in engine.firings] == ["zz-mk", "zz-r"]
    assert [m["__template"] for m in engine.firings[1].matched] == ["zz-go"]
    assert engine.take_output() == "zz-r fired\n"
