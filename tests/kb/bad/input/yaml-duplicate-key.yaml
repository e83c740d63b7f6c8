# expect: KB104 5
nodes:
  system-fault: {level: 0, description: root}
  collision: {parent: execution-failure, level: 1, description: a}
  collision: {parent: execution-failure, level: 1, description: b}
