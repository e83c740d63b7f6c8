# expect: PL103 5
plan: p
root:
  id: top
  speed: fast
  operator: transfer
