# expect: OP102 3
answers:
  - when: {operaton: transfer}
    decline: true
