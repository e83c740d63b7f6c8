# expect: OP112 4
answers:
  - classification: [execution-failure, deviation-detected, collision]
    recovery: pray
