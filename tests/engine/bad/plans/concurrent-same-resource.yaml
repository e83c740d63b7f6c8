# expect: PL113 8
plan: p
root:
  id: top
  operator: pick-and-place
  children:
    - concurrent:
        - {id: b, operator: transfer, resources: [robot-1]}
        - {id: c, operator: feed-part, resources: [robot-1]}
