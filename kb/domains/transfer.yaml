# Transfer: the robot carries a grasped part between two positions.
# The paper recorded Transfer failures (47 examples) with the same kind of
# information as Approach-Grasp (§V-B-1: behavior, body, region, object size,
# hardness, weight), and a part is carried, so part_status of Table II applies
# too (the Fig. 3 example: an unexpected object collides with the gripper and
# the part moves without falling). No public data set exists for it; the
# simulated cell trains it.
name: transfer
operation: transfer
description: >-
  Failures while transferring a grasped part (paper §V-B-1, Fig. 3; simulated training data).
attributes:
  behavior: [normal, failure]
  part_status: [ok, moved, lost]
  failure_type: [collision, fr_collision, obstruction]
  affected_body: [part, tool, fingers]
  tool_region: [front, right, left, back, bottom]
  fingers_region: [left, right, both]
  obj_size: [small, large]
  obj_hardness: [soft, hard]
  obj_weight: [low, high]
top_level: [behavior, part_status]
enabling:
  - [behavior, failure, [failure_type, affected_body]]
  - [failure_type, collision, [obj_size, obj_hardness, obj_weight]]
  - [failure_type, fr_collision, [obj_size, obj_hardness, obj_weight]]
  - [failure_type, obstruction, [obj_size, obj_hardness, obj_weight]]
  - [affected_body, tool, [tool_region]]
  - [affected_body, fingers, [fingers_region]]
features:
  n_windows: 3
  slopes: true
  monotonicity: true
label_map:
  normal: {behavior: normal, part_status: ok}
  collision_part_moved: {behavior: failure, part_status: moved, failure_type: collision}
  collision_part_lost: {behavior: failure, part_status: lost, failure_type: collision}
  collision_in_part: {behavior: failure, failure_type: collision, affected_body: part}
  collision_in_tool: {behavior: failure, failure_type: collision, affected_body: tool}
  fr_collision: {behavior: failure, failure_type: fr_collision}
  obstruction: {behavior: failure, failure_type: obstruction}
  collision: {behavior: failure, failure_type: collision}
