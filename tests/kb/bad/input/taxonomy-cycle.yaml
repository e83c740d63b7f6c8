# expect: KB202 6
nodes:
  system-fault: {level: 0, description: root}
  external-exception: {level: 0, description: root}
  execution-failure: {level: 0, description: root}
  collision: {parent: front-collision, level: 1, description: hit}
  front-collision: {parent: collision, level: 2, description: front}
