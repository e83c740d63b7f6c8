# expect: KB103 8
nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  collision:
    parent: execution-failure
    levle: 1
    description: hit
