# expect: CP102 3
provoke:
  - {kind: slippage, node: [transfer]}
