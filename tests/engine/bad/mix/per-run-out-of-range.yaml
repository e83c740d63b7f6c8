# expect: CP103 2
per_run: 7
faults: [{kind: ft-dropout, nodes: [transfer]}]
