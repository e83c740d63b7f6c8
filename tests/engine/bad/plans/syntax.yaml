# expect: PL100 6
plan: p
root:
  id: top
  operator: [pick-and-place
