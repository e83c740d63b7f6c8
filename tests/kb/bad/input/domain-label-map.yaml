# expect: KB210 10
name: broken
attributes:
  behavior: [normal, failure]
  failure_type: [collision, obstruction]
top_level: [behavior]
enabling:
  - [behavior, failure, [failure_type]]
label_map:
  collision: {behavior: failure, failure_type: colission}
