# expect: OP100 4
answers:
  - classification: [execution-failure, deviation-detected, collision
