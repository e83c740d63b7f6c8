# expect: CP112 3
provoke:
  - {kind: object-still, nodes: [grasp]}
