# expect: CP110 4
nominal: 0.5
provoke:
  - {kind: object-sideways, nodes: [transfer]}
