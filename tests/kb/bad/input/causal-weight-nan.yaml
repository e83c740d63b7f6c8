# expect: KB105 5
links:
  - cause: unexpected-object
    effect: collision
    weight: .nan
    description: a weight that passes every range test
