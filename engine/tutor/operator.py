"""The human operator in the loop (paper §IV-D), the tutor: who answers the supervisor's questions.

When the rules cannot classify a failure with enough support, or no recovery
applies at the top of the plan, the supervisor asks the operator: the
classification at each level of the taxonomy, the explanation (root cause)
and the recovery to apply. The answer is journalled and becomes a new
training example.

Three operators:

- :class:`InteractiveOperator` prompts in a terminal (``--operator interactive``);
- :class:`ScriptedOperator` reads an answers file (``--operator answers.yaml``),
  for scripts and tests;
- :class:`AbsentOperator` answers nothing (the failure is escalated).

The answers file's format is in :mod:`engine.tutor.answers`.

Questions have a ``kind``: ``classify`` (a failure the rules could not
classify), ``clear`` (a strategy such as retract-ask-operator asks for the
cell to be cleared) and ``escalation`` (the top of the plan asks for a replan
or reschedule).

Entries are used once each, in file order: a question takes the first unused
entry whose ``when`` matches it (an entry without ``when`` matches any
question). Errors are ``path:line: [OP1xx] message``.

>>> op = ScriptedOperator.parse('''
... answers:
...   - classification: [execution-failure, collision]
...     recovery: retract-wait-retry
... ''', path="a.yaml")
>>> op.ask(OperatorQuestion(episode="e1", node="n", operation="transfer")).classification
['execution-failure', 'collision']
"""
from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import Any, Protocol, TextIO

from .answers import AnswerEntry, OperatorAnswer, OperatorQuestion, parse_answers, read_answers

__all__ = ["Operator", "ScriptedOperator", "InteractiveOperator", "AbsentOperator", "operator_from_arg"]

log = logging.getLogger(__name__)


class Operator(Protocol):
    def ask(self, question: OperatorQuestion) -> OperatorAnswer: ...


class AbsentOperator:
    """No operator at hand: every question is declined, so the failure is escalated."""

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        return OperatorAnswer(declined=True, source="no-operator")




class ScriptedOperator:
    """Answers from a file; :meth:`load` validates it against a KB when given one."""

    def __init__(self, entries: list[AnswerEntry], path: str = "<answers>") -> None:
        self._entries = entries
        self.path = path
        self.asked: list[OperatorQuestion] = []

    @classmethod
    def load(cls, path: str | Path, kb: Any = None) -> "ScriptedOperator":
        """The answers file at ``path`` (:func:`~engine.tutor.answers.read_answers`)."""
        return cls(read_answers(path, kb), str(Path(path)))

    @classmethod
    def parse(cls, text: str, *, path: str = "<answers>", kb: Any = None) -> "ScriptedOperator":
        """The answers file ``text`` (:func:`~engine.tutor.answers.parse_answers`)."""
        return cls(parse_answers(text, path=path, kb=kb), path)

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        self.asked.append(question)
        for e in self._entries:
            if e.used:
                continue
            w = e.when
            if ("node" in w and w["node"] != question.node) \
                    or ("operation" in w and w["operation"] != question.operation) \
                    or ("question" in w and w["question"] != question.number) \
                    or ("kind" in w and w["kind"] != question.kind):
                continue
            e.used = True
            log.info("operator answer (%s:%s) for %s at %s", self.path, e.answer.line, question.episode,
                     question.node)
            return e.answer
        log.info("no scripted answer for question %d (%s at %s): declined", question.number,
                 question.kind, question.node)
        return OperatorAnswer(declined=True, source="no-answer")

    @property
    def unused(self) -> int:
        return sum(not e.used for e in self._entries)


# ---------------------------------------------------------------- interactive

class InteractiveOperator:
    """Ask in a terminal: the taxonomy level by level, then the cause, then the recovery.

    ``stdin``/``stdout`` are injectable so the prompt can be driven by a script.
    An empty answer accepts the default shown in brackets (the rules' proposal);
    ``?`` declines.
    """

    def __init__(self, kb: Any, stdin: TextIO | None = None, stdout: TextIO | None = None) -> None:
        self.kb = kb
        self.stdin = stdin or sys.stdin
        self.stdout = stdout or sys.stderr

    def _readline(self) -> str:
        """One line typed; ``""`` at the end of input and for input that cannot be read
        (bytes that are not text in the terminal's encoding, a closed stream): nobody
        answering is a decline, never a traceback in the middle of a run."""
        try:
            return self.stdin.readline()
        except (UnicodeDecodeError, OSError, ValueError) as exc:
            log.warning("operator input unreadable (%s): taken as no answer", exc)
            return ""

    def _choose(self, title: str, options: list[str], default: str | None, allow_stop: bool) -> str | None:
        out = self.stdout
        out.write(f"{title}\n")
        for i, o in enumerate(options, 1):
            desc = ""
            tax = getattr(self.kb, "taxonomy", None)
            if tax is not None and o in tax:
                desc = f" - {tax[o].description}"
            out.write(f"  {i}) {o}{desc}\n")
        if allow_stop:
            out.write("  0) stop here (no more detail)\n")
        prompt = f"choice [{default}]: " if default else "choice: "
        while True:
            out.write(prompt)
            out.flush()
            line = self._readline()
            if line == "":
                return "?"  # end of input: nobody is there
            text = line.strip()
            if text == "" and default:
                return default
            if text == "?":
                return "?"
            if text == "0" and allow_stop:
                return None
            if text in options:
                return text
            if text.isdigit() and 1 <= int(text) <= len(options):
                return options[int(text) - 1]
            out.write("  please type a number from the list, a name, or ? to decline\n")

    def _confirm(self, question: OperatorQuestion) -> OperatorAnswer:
        out = self.stdout
        out.write(f"\n--- the supervisor asks ({question.kind}) at node {question.node}: {question.reason}\n")
        while True:
            out.write("done? [y/n]: ")
            out.flush()
            line = self._readline()
            if line == "":
                return OperatorAnswer(declined=True)
            text = line.strip().lower()
            if text in ("y", "yes"):
                return OperatorAnswer(confirmed=True)
            if text in ("n", "no", "?"):
                return OperatorAnswer(declined=True)
            out.write("  please answer y or n\n")

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        if question.kind in ("clear", "escalation"):
            return self._confirm(question)
        out = self.stdout
        out.write(f"\n--- the supervisor asks about failure {question.episode} at node {question.node}"
                  f" ({question.operation or 'no operation'}) ---\n")
        if question.reason:
            out.write(f"why you are asked: {question.reason}\n")
        if question.detection:
            out.write(f"detected: {question.detection}\n")
        if question.proposed:
            out.write(f"the rules reached: {' > '.join(question.proposed)}"
                      + (f" (support {question.support})" if question.support is not None else "") + "\n")
        tax = self.kb.taxonomy
        path: list[str] = []
        options = tax.roots()
        level = 0
        while options:
            default = question.proposed[level] if level < len(question.proposed) else None
            if default not in options:
                # The operator left the rules' path higher up: their proposal for this level is
                # not a child of what was picked, so Enter must not take it.
                default = None
            pick = self._choose(f"classification, level {level}:", options, default, allow_stop=bool(path))
            if pick == "?":
                return OperatorAnswer(declined=True)
            if pick is None:
                break
            path.append(pick)
            options = tax.children(pick)
            level += 1
        explanation = None
        # The rules' candidate causes hold for the failure they proposed; for another one the
        # operator names, ask the causal graph again when the supervisor gave the means.
        same = not question.proposed or (path and path[-1] == question.proposed[-1])
        chains = question.causes if (same or question.causes_for is None) else []
        if path and not chains and question.causes_for is not None:
            chains = question.causes_for(path[-1])
        roots = list(dict.fromkeys(c[0] for c in chains if c))
        default = roots[0] if roots else None
        if not roots:
            roots = sorted(n.name for n in tax if n.family != "execution-failure" and n.parent)
        if roots:
            pick = self._choose("explanation (root cause):", roots, default, allow_stop=True)
            explanation = None if pick in (None, "?") else pick
        recovery = None
        strategies = question.strategies or sorted(getattr(self.kb, "strategies", {}) or {})
        if strategies:
            pick = self._choose("recovery strategy:", strategies, strategies[0], allow_stop=True)
            recovery = None if pick in (None, "?") else pick
        return OperatorAnswer(classification=path, explanation=explanation, recovery=recovery)


def operator_from_arg(arg: str | None, kb: Any) -> Operator:
    """``--operator`` value → operator: None → absent, ``interactive`` → prompt, else an answers file."""
    if not arg:
        return AbsentOperator()
    if arg == "interactive":
        return InteractiveOperator(kb)
    return ScriptedOperator.load(arg, kb=kb)


