# expect: KB220 4
links:
  - cause: unexpected-object
    effect: colision
    weight: 0.6
    description: an object in the way
