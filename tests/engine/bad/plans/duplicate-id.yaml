# expect: PL105 8
plan: p
root:
  id: top
  operator: pick-and-place
  children:
    - {id: a, operator: approach-grasp}
    - {id: a, operator: grasp}
