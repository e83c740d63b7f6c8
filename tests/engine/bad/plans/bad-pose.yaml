# expect: PL115 4
plan: p
positions:
  feeder-1: {approach: [0.4, 0.3], work: [0.40, 0.30, 0.24, 0.0]}
root: {id: top, operator: transfer}
