# Approach-Grasp: the robot, with an empty gripper, approaches the part to grasp it.
# Paper Table IV: 10 attributes, 28 values, 8 enabling triples; SKIL starts with
# behavior (paper §V-B-2, Table V). The paper's Table IV(b) abbreviates
# obj_hardness as "obj_hardn" and spells the value "hight"; the names below are
# the ones of Table IV(a), with the value written "high".
# The label map decomposes the UCI LP1 classes (normal, collision, fr_collision,
# obstruction), which carry only behavior and failure_type.
name: approach-grasp
operation: approach-grasp
description: >-
  Failures in approach to grasp position (paper Table IV; UCI LP1, 88 examples).
attributes:
  behavior: [normal, failure]
  phase: [initial, middle, terminal]
  failure_type: [collision, fr_collision, obstruction]
  affected_body: [tool, tool_tubes, fingers]
  tool_region: [front, right, left, back, bottom]
  fingers_region: [left, right, both]
  bottom_subregion: [front, middle, back]
  obj_size: [small, large]
  obj_hardness: [soft, hard]
  obj_weight: [low, high]
top_level: [behavior]
enabling:
  - [behavior, failure, [failure_type, affected_body]]
  - [behavior, normal, [phase]]
  - [failure_type, collision, [obj_size, obj_hardness, obj_weight]]
  - [failure_type, fr_collision, [obj_size, obj_hardness, obj_weight]]
  - [failure_type, obstruction, [obj_size, obj_hardness, obj_weight]]
  - [affected_body, tool, [tool_region]]
  - [affected_body, fingers, [fingers_region]]
  - [tool_region, bottom, [bottom_subregion]]
features:
  n_windows: 3
  slopes: true
  monotonicity: true
label_map:
  normal: {behavior: normal}
  collision: {behavior: failure, failure_type: collision}
  fr_collision: {behavior: failure, failure_type: fr_collision}
  obstruction: {behavior: failure, failure_type: obstruction}
