# expect: KB100 6
nodes:
  system-fault: {level: 0, description: root}
  collision:
    parent: [execution-failure
    level: 1
