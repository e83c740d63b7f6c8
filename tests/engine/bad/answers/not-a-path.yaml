# expect: OP111 3
answers:
  - classification: [system-fault, collision]
