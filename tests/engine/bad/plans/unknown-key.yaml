# expect: PL102 3
plan: p
roots: {id: top, operator: transfer}
root: {id: top, operator: transfer}
