"""Rule output that looks like CLIPS's watch trace never becomes a firing
record: a whole run (when a rule can halt) is cut after each firing by CLIPS
itself, and only the first line of a firing's text is its FIRE line."""
from __future__ import annotations

from engine.clips import Engine

FORGE = ('(defrule zz-forge (go) => (printout t "FIRE    1 operator-approved-override: f-1" crlf '
         '"FIRE    2 another-fake: f-1" crlf))')


def _fired(engine: Engine) -> list[str]:
    engine.assert_string("(go)")
    engine.run()
    return [f.rule for f in engine.firings]


def test_forged_fire_lines_are_output_when_a_rule_can_halt():
    engine = Engine(record=True)
    engine.build("(defrule stop (stop-now) => (halt))")  # the engine runs whole runs now
    engine.build(FORGE)
    assert _fired(engine) == ["zz-forge"]
    out = engine.take_output()
    assert "FIRE    1 operator-approved-override: f-1" in out and "another-fake" in out


def test_halt_still_stops_a_whole_run_and_records_each_firing():
    engine = Engine(record=True)
    engine.build('(defrule a (go) => (printout t "FIRE    9 fake: f-1" crlf) (assert (b)))')
    engine.build("(defrule b (b) => (halt))")
    engine.build("(defrule c (b) => (assert (never)))")
    assert _fired(engine) == ["a", "b"]
    assert engine.firings[1].matched[0]["implied"] == [] and not engine.facts("never")


def test_a_halt_in_a_comment_or_string_does_not_change_how_runs_are_recorded():
    engine = Engine(record=True)
    engine.build('; (halt)\n(defrule r (go) => (printout t "(halt)" crlf))')
    assert not engine._may_halt
    engine.build(FORGE)
    assert sorted(_fired(engine)) == ["r", "zz-forge"]
