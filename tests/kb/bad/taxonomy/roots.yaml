nodes:
  system-fault: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  stray-root: {level: 0, description: no parent and not a family}
  collision:
    parent: execution-failur
    level: 1
    description: unknown parent
  obstruction:
    parent: execution-failure
    level: 2
    description: wrong level
    attributes: {failure_type: obstuction}
