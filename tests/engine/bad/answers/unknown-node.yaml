# expect: OP110 3
answers:
  - classification: [execution-failure, deviation-detected, colision]
