"""The human operator in the loop: a scripted operator's answers and the interactive prompt
(the answers-file format's refusals are in test_tutor_answers.py)."""
from __future__ import annotations

import io

from engine.tutor import InteractiveOperator, OperatorQuestion, ScriptedOperator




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
