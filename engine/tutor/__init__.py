"""The tutor: the human operator of the paper (§IV-D), who answers what the rules cannot, and what is learned from it.

- :mod:`.answers`: the questions, the answers and the answers-file format;
- :mod:`.operator`: who answers: a terminal prompt, an answers file, or nobody;
- :mod:`.relearn`: answers become examples, re-learned into rules hot-loaded into the running engine.
"""
from .answers import QUESTION_KINDS, OperatorAnswer, OperatorAnswersError, OperatorQuestion
from .operator import AbsentOperator, InteractiveOperator, Operator, ScriptedOperator, operator_from_arg
from .relearn import LearnResult, Trainer

__all__ = ["OperatorQuestion", "OperatorAnswer", "Operator", "ScriptedOperator", "InteractiveOperator",
           "AbsentOperator", "OperatorAnswersError", "operator_from_arg", "QUESTION_KINDS",
           "LearnResult", "Trainer"]
