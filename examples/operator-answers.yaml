# Operator answers for `cellsup run PLAN --operator examples/operator-answers.yaml`.
#
# The supervisor asks the operator three kinds of questions:
#   classify   - a failure its rules could not classify with enough support:
#                the classification at each taxonomy level (family first, or just
#                the deepest node), the explanation (the root cause, a taxonomy node)
#                and the recovery strategy to apply (kb/operators.yaml strategies);
#   clear      - a strategy such as retract-ask-operator asks for the cell to be
#                cleared before retrying: `confirm: true` says it was done;
#   escalation - nothing in the plan could recover: a replan/reschedule request.
# Each question takes the first unused entry whose `when` matches it (node,
# operation, kind, question number); an entry without `when` matches any question.
# No matching entry means "no answer": the failure is escalated.
# Every classification answer becomes a training example (source: operator).
answers:
  - when: {kind: classify, operation: approach-ungrasp}
    classification: [execution-failure, deviation-detected, obstruction]
    explanation: unexpected-stopped-object
    recovery: retract-ask-operator
  - when: {kind: classify, operation: transfer}
    classification: [collision-in-tool]
    attributes: {behavior: failure, failure_type: collision, affected_body: tool}
    explanation: unexpected-moving-object
    recovery: retract-wait-retry
  - when: {kind: classify, operation: approach-grasp}
    classification: [obstruction]
    explanation: misplaced-part
    recovery: retract-ask-operator
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: escalation}, confirm: true}
