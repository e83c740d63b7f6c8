"""Red team P7: ``kb show rules`` reads each rule's salience where CLIPS prints
it, right after the rule's name and comment. It searched the whole printed
rule for ``(declare (salience ...))``, and a string holding the words many
times made the search quadratic (10,000 of them: 23 s, a megabyte some
minutes) after a load that passed every check. The bound below is a hang
guard on a shared machine, not a speed target.
"""
from __future__ import annotations

import time

from engine.cli.kb_cmd import rule_table
from engine.clips import Engine

K = 20_000   # ~380 KB of "(declare (salience " in one string: minutes with the search


def _table(tmp_path, text):
    f = tmp_path / "s.clp"
    f.write_text(text)
    engine = Engine(trust=False, record=False)
    engine.load_rules([f])
    t0 = time.perf_counter()
    rows = rule_table(engine)[str(f)]
    return rows, time.perf_counter() - t0


def test_the_words_in_an_action_string_are_no_salience_and_cost_one_look(tmp_path):
    text = ('(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (printout t "'
            + "(declare (salience " * K + '" crlf))\n')
    rows, took = _table(tmp_path, text)
    assert [(r["name"], r["salience"]) for r in rows] == [("zz-r", "0")] and took < 30


def test_the_salience_after_a_comment_full_of_the_words_is_read(tmp_path):
    text = ('(deffacts zz-d (zz-go))\n(defrule zz-r "' + "(declare (salience " * K
            + '" (declare (salience 7)) (zz-go) => (printout t "' + "x (salience " * K + '" crlf))\n'
            + '(defrule zz-s (declare (salience -3)) (zz-go) => )\n')
    rows, took = _table(tmp_path, text)
    assert [(r["name"], r["salience"]) for r in rows] == [("zz-r", "7"), ("zz-s", "-3")] and took < 30
    assert rows[0]["doc"].startswith("(declare (salience (declare")
