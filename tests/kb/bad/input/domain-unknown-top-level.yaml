# expect: KB210 6
name: broken
attributes:
  behavior: [normal, failure]
  failure_type: [collision, obstruction]
top_level: [behavior, part_status]
enabling:
  - [behavior, failure, [failure_type]]
