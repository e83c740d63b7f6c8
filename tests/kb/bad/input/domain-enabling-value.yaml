# expect: KB210 8
name: broken
attributes:
  behavior: [normal, failure]
  failure_type: [collision, obstruction]
top_level: [behavior]
enabling:
  - [behavior, broken, [failure_type]]
