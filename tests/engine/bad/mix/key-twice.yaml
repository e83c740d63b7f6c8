# expect: CP102 4
nominal: 0.2
provoke: [{kind: slippage, nodes: [transfer]}]
nominal: 0.3
