# expect: PL104 7
plan: p
root:
  id: top
  operator: pick-and-place
  children:
    - {id: a}
