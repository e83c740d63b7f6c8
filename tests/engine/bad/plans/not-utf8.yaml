# expect: PL100 -
plan: "café"
