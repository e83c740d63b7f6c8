nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  collision:
    parent: front-collision
    level: 2
    description: loops back
  front-collision:
    parent: collision
    level: 3
    description: loops back
