name: unreachable
attributes:
  behavior: [normal, failure]
  failure_type: [collision, obstruction]
  collision_type: [part, tool]
top_level: [behavior]
enabling:
  - [behavior, failure, [failure_type]]
label_map:
  tool: {behavior: normal, failure_type: collision}
