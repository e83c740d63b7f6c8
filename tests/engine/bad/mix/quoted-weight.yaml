# expect: CP103 3
faults:
  - {kind: ft-dropout, nodes: [transfer], weight: "0.5"}
