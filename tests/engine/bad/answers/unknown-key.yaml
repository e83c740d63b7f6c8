# expect: OP102 4
answers:
  - classification: [execution-failure, deviation-detected, collision]
    recovry: retract-wait-retry
