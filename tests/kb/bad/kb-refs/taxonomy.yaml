nodes:
  system-fault: {level: 0, description: root}
  gripper-fault: {parent: system-fault, level: 1, description: gripper}
  external-exception: {level: 0, description: root}
  unexpected-object: {parent: external-exception, level: 1, description: object}
  execution-failure: {level: 0, description: root}
  collision: {parent: execution-failure, level: 1, description: hit}
  part-lost: {parent: execution-failure, level: 1, description: dropped}
