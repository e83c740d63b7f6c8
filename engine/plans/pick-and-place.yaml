# The <<Pick and Place>> macro-operation of Fig. 17 for the B-LEARN cell:
# pick the part from feeder 1, place it in the jig of fixture 1.
# While the robot transfers the part, feeder 1 presents the next part
# (a concurrent stage: the two nodes use different resources).
plan: pick-and-place
description: Pick and Place of a part (paper Fig. 17) in the B-LEARN cell
cell: blearn_cell
initial_state:
  - [at, robot-1, home]
  - [part-at, part-1, feeder-1]
  - [gripper-empty, robot-1]
  - [feeder-stocked, feeder-1]
  - [tool-on, robot-1, gripper-1]
  - [tool-required, gripper-1]        # the tool this plan's nodes need (checked on a failure)
  - [tool-in-magazine, gripper-2]
  - [tool-in-magazine, gripper-3]
positions:
  # taught poses of the tool mount point [x, y, z, q] (m, rad) in the cell frame:
  # approach = above the place, work = where the part is grasped or released
  home: [0.30, 0.0, 0.40, 0.0]
  feeder-1: {approach: [0.40, 0.30, 0.34, 0.0], work: [0.40, 0.30, 0.24, 0.0]}
  fixture-1: {approach: [0.55, 0.0, 0.333, 0.0], work: [0.55, 0.0, 0.233, 0.0]}
  # the positioning device of Fig. 3, on feeder 2: a nest with sloping walls that re-seats a
  # part put down in it; touch = where the closed finger tips touch the top of a seated part
  # (its position is calibrated by touching it there before it is grasped again)
  positioning-device: {approach: [0.40, -0.30, 0.34, 0.0], work: [0.40, -0.30, 0.24, 0.0],
                       touch: [0.40, -0.30, 0.278, 0.0]}
recovery_places:
  regrasp-after-calibration: positioning-device
root:
  id: pick-and-place
  operator: pick-and-place
  operands: {robot: robot-1, part: part-1, from: feeder-1, to: fixture-1}
  resources: [robot-1, gripper-1]
  children:
    - id: pick
      operator: pick
      operands: {robot: robot-1, part: part-1, place: feeder-1, tool: gripper-1}
      resources: [robot-1, gripper-1]
      children:
        - id: move-to-feeder
          operator: move
          operands: {robot: robot-1, from: home, to: feeder-1}
          resources: [robot-1]
        - id: approach-grasp
          operator: approach-grasp
          operands: {robot: robot-1, part: part-1, place: feeder-1, tool: gripper-1}
          resources: [robot-1, gripper-1]
        - id: grasp
          operator: grasp
          operands: {robot: robot-1, part: part-1, place: feeder-1, tool: gripper-1}
          resources: [gripper-1]
        - id: depart-feeder
          operator: depart
          operands: {robot: robot-1, place: feeder-1}
          resources: [robot-1]
    - id: place
      operator: place
      operands: {robot: robot-1, part: part-1, place: fixture-1}
      resources: [robot-1, gripper-1]
      children:
        - concurrent:
            - id: transfer
              operator: transfer
              operands: {robot: robot-1, part: part-1, from: feeder-1, to: fixture-1}
              resources: [robot-1, gripper-1]
              speed: 2.0
            - id: feed-next-part
              operator: feed-part
              operands: {feeder: feeder-1, part: part-2}
              resources: [feeder-1]
        - id: approach-ungrasp
          operator: approach-ungrasp
          operands: {robot: robot-1, part: part-1, place: fixture-1}
          resources: [robot-1, gripper-1]
        - id: ungrasp
          operator: ungrasp
          operands: {robot: robot-1, part: part-1, place: fixture-1}
          resources: [gripper-1]
        - id: depart-fixture
          operator: depart
          operands: {robot: robot-1, place: fixture-1}
          resources: [robot-1]
