name: broken
attributes:
  behavior: [normal, failure]
  failure_type: [collision, obstruction]
top_level: [behavior, part_status]
enabling:
  - [behavior, failure, [failure_type]]
  - [behaviour, failure, [failure_type]]
  - [behavior, failed, [failure_type]]
label_map:
  normal: {behavior: normal}
  collision: {behavior: failure, failure_type: colision}
