# expect: KB201 6
nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  collision: {parent: execution-failur, level: 1, description: hit}
