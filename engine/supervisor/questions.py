"""The supervisor's questions to the human operator, and what the answers change (paper §II, §IV-D).

The dispatcher coordinates the interaction with the human operator through
:class:`HumanOperatorQuestions`: when the rules cannot classify a failure with
enough support it asks for a classification (``classify``); a recovery strategy
that needs the human operator asks to clear the cell (``clear``); from the top of
the plan it asks to replan or reschedule (``escalation``). A classification is
taken into the diagnosis (a ``diagnosis`` fact of source ``operator``) and, with a
trainer, becomes a training example the rules may be re-learned from.
"""
from __future__ import annotations

from typing import Any, Callable

from engine.plans import PlanNode
from engine.tutor import OperatorAnswer, OperatorQuestion
from engine.supervisor.recovery import Failure, diagnosis_fact, strips_operator

__all__ = ["HumanOperatorQuestions"]


class HumanOperatorQuestions:
    """Ask the human operator about failures and take the answers in.

    Parameters
    ----------
    kb, engine : the ``KnowledgeBase`` and the CLIPS engine.
    diagnoser : the :class:`~engine.supervisor.diagnoser.Diagnoser` answers are applied to.
    human_operator : who answers (``engine.tutor``: scripted, on a terminal, absent).
    trainer : an :class:`engine.tutor.Trainer`, or None (no re-learning).
    say, record : the supervisor's readable account and journal record.
    """

    def __init__(self, kb: Any, engine: Any, diagnoser: Any, human_operator: Any, trainer: Any = None, *,
                 say: Callable, record: Callable) -> None:
        self.kb = kb
        self.engine = engine
        self.diagnoser = diagnoser
        self.human_operator = human_operator
        self.trainer = trainer
        self._say = say
        self._rec = record
        self._n_questions = 0
        self.relearned: list[dict] = []   # what re-learning did in this run

    def new_run(self) -> None:
        """Questions are numbered per run; the run's re-learning starts empty."""
        self._n_questions = 0
        self.relearned = []

    def ask(self, node: PlanNode, failure: Failure, *, reason: str, kind: str = "classify") -> OperatorAnswer:
        """Ask the human operator to classify a failure (``kind`` classify), clear the cell
        (clear) or replan (escalation); a classification is taken into the diagnosis and,
        with a trainer, into the examples the rules are re-learned from."""
        d = failure.diagnosis
        self._n_questions += 1
        q = OperatorQuestion(episode=failure.report.episode, node=node.id, operation=failure.symptom.operation,
                             kind=kind, number=self._n_questions, detection=failure.report.detection,
                             proposed=list(d.path), support=d.support,
                             causes=[c.get("nodes", []) for c in d.causes],
                             strategies=list(getattr(strips_operator(self.kb, node.operator), "recovery", [])
                                             or []),
                             reason=reason,
                             causes_for=lambda f: [c.get("nodes", []) for c in
                                                   self.diagnoser.explain(f, failure.symptom.sensors)])
        self._rec("operator-question", node, failure.report.episode, question=kind, reason=reason,
                  proposed=d.path)
        self._say("operator", f"{node.id}: asking the operator ({reason})", node=node.id)
        answer = self.human_operator.ask(q)
        self._rec("operator-answer", node, failure.report.episode, answer=answer.to_dict())
        if kind == "classify":
            failure.report.operator = answer.to_dict()
        else:
            failure.report.requests.append({"kind": kind, "reason": reason, **answer.to_dict()})
        if kind == "classify" and not answer.declined and answer.classification:
            self.diagnoser.apply_answer(d, answer, failure.symptom)
            self.engine.assert_fact("diagnosis", **diagnosis_fact(
                self.kb, failure.clips_episode, answer.failure, "operator", "classified by the operator"))
            self._say("operator", f"{node.id}: operator says " + " > ".join(answer.classification)
                      + (f", caused by {answer.explanation}" if answer.explanation else ""), node=node.id)
            if self.trainer is not None and failure.symptom.window is not None and failure.symptom.operation:
                self._learn_from_answer(node, failure)
        elif answer.declined:
            self._say("operator", f"{node.id}: the operator gives no answer", node=node.id)
        return answer

    def _learn_from_answer(self, node: PlanNode, failure: Failure) -> None:
        """The human operator's classification becomes a training example; the trainer may re-learn."""
        operation = failure.symptom.operation
        info = self.trainer.add_operator_example(operation, failure.diagnosis.attributes,
                                                 failure.symptom.window, failure.symptom.trace,
                                                 episode=failure.report.episode)
        self._rec("example-added", node, failure.report.episode, **info)
        if not info.get("relearned"):
            return
        relearned = info["relearned"]
        self.relearned.append(relearned)
        self._rec("relearned", node, failure.report.episode, **relearned)
        if relearned.get("loaded", True):
            self._say("learn", f"re-learned {operation}: {relearned.get('rules')} rules "
                      f"hot-loaded", node=node.id)
        else:
            diags = relearned.get("diagnostics") or []
            why = relearned.get("reason") or (str(diags[0]) if diags else "the new rules were refused")
            self._say("learn", f"re-learning {operation} did not load ({why}); "
                      f"the previous rules stay", node=node.id)
