# expect: OP101 3
answers:
  - when: {node: transfer}
