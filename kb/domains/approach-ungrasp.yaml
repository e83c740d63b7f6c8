# Approach-Ungrasp: the robot, holding a part, approaches the final position.
# Paper Table II: classification attributes (a) and enabling triples (b);
# top-level attributes behavior and part_status (paper §V-B-2). The label map
# decomposes the paper's seven failure classes (§V-B-1, Fig. 19) and the UCI
# LP4 classes (normal, collision, obstruction), which are coarser: a UCI
# "collision" says nothing about the collision type or the part.
name: approach-ungrasp
operation: approach-ungrasp
description: >-
  Failures in approach to ungrasp position (paper Table II; UCI LP4, 117 examples).
attributes:
  behavior: [normal, failure]
  part_status: [ok, moved, lost]
  failure_type: [collision, obstruction]
  collision_type: [part, tool, front]
top_level: [behavior, part_status]
enabling:
  - [behavior, failure, [failure_type]]
  - [failure_type, collision, [collision_type]]
features:
  n_windows: 3
  slopes: true
  monotonicity: true
label_map:
  # the paper's seven classes, 0..6
  normal: {behavior: normal, part_status: ok}
  collision_in_part_part_moved: {behavior: failure, part_status: moved, failure_type: collision, collision_type: part}
  collision_in_part_part_lost: {behavior: failure, part_status: lost, failure_type: collision, collision_type: part}
  collision_in_tool: {behavior: failure, failure_type: collision, collision_type: tool}
  front_collision_part_moved: {behavior: failure, part_status: moved, failure_type: collision, collision_type: front}
  front_collision_part_lost: {behavior: failure, part_status: lost, failure_type: collision, collision_type: front}
  obstruction: {behavior: failure, failure_type: obstruction}
  # UCI LP4 (normal and obstruction read as above)
  collision: {behavior: failure, failure_type: collision}
