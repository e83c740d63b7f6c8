# expect: OP103 4
answers:
  - when: {kind: clear}
    confirm: maybe
