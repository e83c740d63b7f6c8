# expect: CP103 3
provoke:
  - {kind: slippage, nodes: [transfer], weight: !!int many}
