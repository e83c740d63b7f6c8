# expect: KB101 6
nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  collision: {parent: execution-failure, level: one, description: hit}
