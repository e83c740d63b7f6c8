nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: zero, description: root}
  execution-failure: {level: 0}
  collision:
    parent: execution-failure
    level: 1
    description: hit
    colour: red
