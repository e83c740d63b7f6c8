"""The checker reads variables and white space exactly as CLIPS's scanner does:
a variable name starts with a letter (``?1`` is a wildcard followed by an
error in CLIPS), and a vertical tab is no white space but a token of its own."""
from __future__ import annotations

import clips
import pytest

from kb.clp import check_clp


@pytest.mark.parametrize("text", [
    "(deffunction f (?1) 1)",
    "(defrule r ?1 <- (a) => (retract ?1))",
    "(defrule r (a $?2x) =>)",
    "(defrule r (a ?-x) =>)",
    "(deffacts d\v(a))",
    "(defglobal ?*x* = 1 ?*y* =\v2)",
])
def test_text_clips_refuses_is_refused(text):
    env = clips.Environment()
    with pytest.raises(clips.CLIPSError):
        env.build(text)
    assert [d.code for d in check_clp(text, "t.clp")] == ["KB301"]


@pytest.mark.parametrize("text", [
    "(defrule r ?f <- (a ?x $?rest ? $?) => (retract ?f))",
    "(defglobal ?*x* = 1)",
    "(deffunction f (?\u00e4x) ?\u00e4x)",
    "(deffacts d\f(a)\t(b))",
])
def test_text_clips_takes_is_taken(text):
    clips.Environment().build(text)
    assert check_clp(text, "t.clp") == []


def test_the_shell_splits_typed_input_where_clips_would():
    """What the shell runs form by form: a ')' or ';' inside a string or comment
    neither closes nor opens anything, and an unclosed list waits for more input."""
    from kb.clp import open_parens, split_forms

    text = '(printout t ")" crlf) ; (halt\n(assert (a "b;c")) ?*g*\n'
    assert [form for _, form in split_forms(text)] == ['(printout t ")" crlf)', '(assert (a "b;c"))', "?*g*"]
    assert open_parens(text) == 0
    assert open_parens('(defrule r\n  (a "x)") =>') == 1


def test_the_tokens_are_those_the_check_reads():
    from kb.clp import read_forms, tokenize

    text = '(deffacts d (a "x\\"y" ?v $?w 1.5e3))'
    kinds = [k for k, _, _ in tokenize(text)]
    assert kinds.count("lp") == kinds.count("rp") == 2
    fact = read_forms(text)[0].items[2]
    assert [a.text for a in fact.items] == ["a", '"x\\"y"', "?v", "$?w", "1.5e3"]
