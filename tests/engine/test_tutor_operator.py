"""The operator in the loop: answers files (validated against the real KB) and the interactive prompt."""
from __future__ import annotations

import io

import pytest

from engine.tutor import (
    InteractiveOperator, OperatorAnswersError, OperatorQuestion, ScriptedOperator, operator_from_arg,
)




def _q(node="approach-ungrasp", operation="approach-ungrasp", number=1, kind="classify"):
    return OperatorQuestion(episode="e1", node=node, operation=operation, number=number, kind=kind)


def test_answers_match_in_order_and_are_used_once(kb):
    op = ScriptedOperator.parse("""
answers:
  - when: {operation: transfer}
    classification: [front-collision]
    explanation: unexpected-stopped-object
    recovery: retract-ask-operator
  - classification: [execution-failure, deviation-detected, collision]
    recovery: retract-wait-retry
""", path="a.yaml", kb=kb)
    # first question is not a transfer: the second (unconditional) entry answers it
    a1 = op.ask(_q())
    assert a1.classification == ["execution-failure", "deviation-detected", "collision"]
    # a lone deepest node stands for its whole taxonomy path
    a2 = op.ask(_q(node="transfer", operation="transfer", number=2))
    assert a2.classification == kb.taxonomy.path("front-collision")
    assert a2.explanation == "unexpected-stopped-object" and a2.recovery == "retract-ask-operator"
    # nothing left: the operator declines, so the supervisor escalates
    assert op.ask(_q(number=3)).declined
    assert op.unused == 0


@pytest.mark.parametrize("text, line, code", [
    ("answers:\n  - classification: [colision]\n", 2, "OP110"),
    ("answers:\n  - classification: [execution-failure, front-collision]\n", 2, "OP111"),
    ("answers:\n  - classification: [collision]\n    recovery: pray\n", 3, "OP112"),
    ("answers:\n  - classification: [collision]\n    explanation: gremlins\n", 3, "OP113"),
    ("answers:\n  - classification: [collision]\n    colour: red\n", 3, "OP102"),
    ("answers:\n  - when: {nod: x}\n    decline: true\n", 2, "OP102"),
    ("answers:\n  - explanation: misplaced-part\n", 2, "OP101"),
    ("answer:\n  - decline: true\n", 1, "OP101"),
    ("answers:\n  - classification: [collision\n", 3, "OP100"),
])
def test_bad_answers_files_name_line_and_code(tmp_path, kb, text, line, code):
    path = tmp_path / "answers.yaml"
    path.write_text(text)
    with pytest.raises(OperatorAnswersError) as info:
        operator_from_arg(str(path), kb)
    d = info.value.diagnostics[0]
    assert (d.path, d.line, d.code) == (str(path), line, code), str(info.value)


def test_interactive_prompt_walks_the_taxonomy(kb):
    # Type: execution-failure, deviation-detected, collision, front-collision, then stop
    # (the prompt offers the children of each choice), accept the proposed cause, pick a strategy.
    tax = kb.taxonomy
    path = tax.path("front-collision")
    lines = []
    for name in path:
        lines.append(name)
    if tax.children("front-collision"):
        lines.append("0")
    lines += ["", "retract-ask-operator"]
    out = io.StringIO()
    op = InteractiveOperator(kb, stdin=io.StringIO("\n".join(lines) + "\n"), stdout=out)
    q = _q()
    q.causes = [["unexpected-stopped-object", "front-collision"]]
    q.strategies = ["retract-wait-retry", "retract-ask-operator"]
    ans = op.ask(q)
    assert ans.classification == path
    assert ans.explanation == "unexpected-stopped-object"
    assert ans.recovery == "retract-ask-operator"
    assert "classification, level 0" in out.getvalue()


def test_interactive_prompt_declines_on_question_mark_or_end_of_input(kb):
    op = InteractiveOperator(kb, stdin=io.StringIO("?\n"), stdout=io.StringIO())
    assert op.ask(_q()).declined
    op = InteractiveOperator(kb, stdin=io.StringIO(""), stdout=io.StringIO())
    assert op.ask(_q()).declined


def test_interactive_prompt_rejects_nonsense_then_accepts(kb):
    out = io.StringIO()
    op = InteractiveOperator(kb, stdin=io.StringIO("banana\n99\nsystem-fault\n0\n0\n0\n"), stdout=out)
    ans = op.ask(_q())
    assert ans.classification == ["system-fault"]
    assert "please type a number" in out.getvalue()
