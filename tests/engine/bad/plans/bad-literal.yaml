# expect: PL114 4
plan: p
initial_state:
  - [at, [robot-1, home]]
root: {id: top, operator: transfer}
