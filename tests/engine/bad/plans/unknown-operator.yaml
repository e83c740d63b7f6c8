# expect: PL110 5
plan: p
root:
  id: top
  operator: pick-and-plaice
