"""Review of the operator in the loop: answers files a user gets wrong, and the interactive prompt.

Each case here was a bug: a file that loaded but stopped the run at its first
question with a ValueError, or whose answer was silently never used, or
whose attributes were silently dropped from the training example; and a
prompt whose default could make a classification that is no taxonomy path.
"""
from __future__ import annotations

import io
import subprocess
import sys

import pytest

from engine.tutor import (
    InteractiveOperator, OperatorAnswersError, OperatorQuestion, ScriptedOperator, operator_from_arg,
)




def _q(node="n1", operation="transfer", number=1, kind="classify"):
    return OperatorQuestion(episode="e1", node=node, operation=operation, number=number, kind=kind)


@pytest.mark.parametrize("text, line, code", [
    # unknown taxonomy nodes, strategies and causes, unknown keys, syntax
    ("answers:\n  - classification: [colision]\n", 2, "OP110"),
    ("answers:\n  - classification: [execution-failure, front-collision]\n", 2, "OP111"),
    ("answers:\n  - classification: [collision]\n    recovery: pray\n", 3, "OP112"),
    ("answers:\n  - classification: [collision]\n    explanation: gremlins\n", 3, "OP113"),
    ("answers:\n  - classification: [collision]\n    colour: red\n", 3, "OP102"),
    ("answers:\n  - when: {nod: x}\n    decline: true\n", 2, "OP102"),
    ("answers:\n  - explanation: misplaced-part\n", 2, "OP101"),
    ("answer:\n  - decline: true\n", 1, "OP101"),
    ("answers:\n  - classification: [collision\n", 3, "OP100"),
    # a question number that is not a number stopped the run at the first question (ValueError)
    ("answers:\n  - when: {question: first}\n    decline: true\n", 2, "OP103"),
    ("answers:\n  - when: {question: 0}\n    decline: true\n", 2, "OP103"),
    ("answers:\n  - when: {question: true}\n    decline: true\n", 2, "OP103"),
    # a misspelt kind or operation, or a list, matched no question: the answer was never used
    ("answers:\n  - when: {kind: clasify}\n    decline: true\n", 2, "OP114"),
    ("answers:\n  - when: {operation: aproach-ungrasp}\n    decline: true\n", 2, "OP114"),
    ("answers:\n  - when: {node: [a, b]}\n    decline: true\n", 2, "OP103"),
    # attributes become the example's labels: unknown ones were dropped without a word
    ("answers:\n  - when: {operation: transfer}\n    classification: [collision]\n"
     "    attributes: {behaviour: failure}\n", 4, "OP115"),
    ("answers:\n  - when: {operation: transfer}\n    classification: [collision]\n"
     "    attributes: {failure_type: crash}\n", 4, "OP115"),
    # collision_type is an approach-ungrasp attribute, not one of transfer's
    ("answers:\n  - when: {operation: transfer}\n    classification: [collision]\n"
     "    attributes: {collision_type: front}\n", 4, "OP115"),
    ("answers:\n  - classification: [collision]\n    attributes: {behavior: [failure]}\n", 3, "OP103"),
    # a key given twice: YAML keeps the last one silently
    ("answers:\n  - classification: [collision]\n    classification: [obstruction]\n", 3, "OP104"),
    # declining and answering at once: the supervisor took "declined" and dropped the rest
    ("answers:\n  - classification: [collision]\n    decline: true\n", 2, "OP101"),
    # an empty or list-valued explanation/recovery was reported as the strategy "None"
    ("answers:\n  - classification: [collision]\n    recovery:\n", 3, "OP103"),
    ("answers:\n  - classification: [collision]\n    explanation: [misplaced-part]\n", 3, "OP103"),
    # attributes that contradict the classification labelled the example against the operator's word
    ("answers:\n  - when: {operation: transfer}\n    classification: [obstruction]\n"
     "    attributes: {behavior: failure, failure_type: collision}\n", 2, "OP116"),
    ("answers:\n  - when: {operation: transfer}\n    classification: [collision-in-tool]\n"
     "    attributes: {failure_type: collision, affected_body: fingers}\n", 2, "OP116"),
    ("answers:\n  - classification: [part-lost]\n    attributes: {behavior: normal}\n", 2, "OP116"),
])
def test_bad_answers_are_refused_with_line_and_code(tmp_path, kb, text, line, code):
    path = tmp_path / "answers.yaml"
    path.write_text(text)
    with pytest.raises(OperatorAnswersError) as info:
        operator_from_arg(str(path), kb)
    d = info.value.diagnostics[0]
    assert (d.path, d.line, d.code) == (str(path), line, code), str(info.value)


def test_good_answers_still_load_and_match(kb):
    op = ScriptedOperator.parse("""
answers:
  - when: {question: 2, kind: classify, operation: transfer}
    classification: [collision-in-tool]
    attributes: {behavior: failure, failure_type: collision, affected_body: tool}
  - when: {kind: clear}
    confirm: true
""", path="a.yaml", kb=kb)
    assert op.ask(_q(number=1)).declined                      # question 1: no entry for it
    a = op.ask(_q(number=2))
    assert a.failure == "collision-in-tool" and a.attributes["affected_body"] == "tool"
    assert op.ask(_q(kind="clear", number=3)).confirmed


def test_shipped_answers_files_are_valid(kb):
    from pathlib import Path

    from engine.demo import DEMO_ANSWERS

    ScriptedOperator.parse(DEMO_ANSWERS, path="demo", kb=kb)
    ScriptedOperator.load(Path(__file__).resolve().parents[2] / "examples" / "operator-answers.yaml", kb=kb)


def test_cli_run_with_a_bad_answers_file_fails_before_the_cell_starts(tmp_path):
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  - when: {question: first}\n    decline: true\n")
    journal = tmp_path / "j.db"
    r = subprocess.run([sys.executable, "-m", "engine", "run", "examples/plans/pick-and-place.yaml",
                        "--operator", str(answers), "--journal", str(journal), "--nominal-runs", "0"],
                       capture_output=True, text=True, timeout=120,
                       cwd=str(__import__("pathlib").Path(__file__).resolve().parents[2]))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert f"{answers}:2: [OP103]" in r.stderr
    assert not journal.exists()   # nothing ran, nothing half-written


def test_prompt_default_is_never_a_node_outside_the_choices(kb):
    # The rules proposed ... collision-in-fingers > collision-in-left-finger; the operator picks
    # collision-in-tool-bottom instead and presses Enter at the next level: the rules' proposal
    # for that level (collision-in-left-finger) is no child of it and must not be the default.
    tax = kb.taxonomy
    proposed = tax.path("collision-in-left-finger")
    path = tax.path("collision-in-tool-bottom")
    assert len(path) == len(proposed) - 1 and tax.children(path[-1])
    lines = path + ["", "1"]      # Enter (no default there: asked again), then the first child
    lines += ["0", "0"]           # no cause, no recovery
    out = io.StringIO()
    op = InteractiveOperator(kb, stdin=io.StringIO("\n".join(lines) + "\n"), stdout=out)
    q = _q(operation="transfer")
    q.proposed = proposed
    ans = op.ask(q)
    assert ans.classification == tax.path(ans.classification[-1])   # a path down the taxonomy
    assert ans.classification == path + [tax.children(path[-1])[0]]
    assert "collision-in-left-finger" not in ans.classification


def test_prompt_fed_garbage_then_end_of_input_declines_without_looping(kb):
    garbage = "\n".join(["banana", "-1", "1e9", "\x00", "??"] * 200) + "\n"
    op = InteractiveOperator(kb, stdin=io.StringIO(garbage), stdout=io.StringIO())
    assert op.ask(_q()).declined
    op = InteractiveOperator(kb, stdin=io.StringIO("maybe\nperhaps\n"), stdout=io.StringIO())
    assert op.ask(_q(kind="clear")).declined


@pytest.mark.parametrize("kind", ["classify", "clear"])
def test_prompt_on_unreadable_input_declines_instead_of_crashing(kb, kind):
    # Bytes that are not UTF-8 (a binary piped in by mistake) raised UnicodeDecodeError
    # out of the prompt, and a closed stream ValueError: a traceback in the middle of a run.
    raw = io.TextIOWrapper(io.BytesIO(b"\xff\xfe\x00garbage\n" * 3), encoding="utf-8")
    assert InteractiveOperator(kb, stdin=raw, stdout=io.StringIO()).ask(_q(kind=kind)).declined
    closed = io.StringIO("1\n")
    closed.close()
    assert InteractiveOperator(kb, stdin=closed, stdout=io.StringIO()).ask(_q(kind=kind)).declined
