# expect: KB101 5
links:
  - cause: unexpected-object
    effect: collision
    weight: high
    description: an object in the way
