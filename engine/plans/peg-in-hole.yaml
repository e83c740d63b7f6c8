# Pick a peg from feeder 1 and mate it into the hole of the base part held by
# the jig of fixture 1 (paper §I: Peg-into-Hole is a primitive, compliant
# operator; Mate is the operation above it).
plan: peg-in-hole
description: Pick a peg and insert it into the base part (Mate with Peg-into-Hole)
cell: blearn_cell
initial_state:
  - [at, robot-1, home]
  - [part-at, peg-1, feeder-1]
  - [base-ready, base-1]
  - [gripper-empty, robot-1]
  - [feeder-stocked, feeder-1]
  - [tool-on, robot-1, gripper-1]
positions:
  # taught poses of the tool mount point [x, y, z, q] (m, rad); base-1 sits in the jig
  home: [0.30, 0.0, 0.40, 0.0]
  feeder-1: {approach: [0.40, 0.30, 0.34, 0.0], work: [0.40, 0.30, 0.24, 0.0]}
  base-1: {approach: [0.55, 0.0, 0.333, 0.0], work: [0.55, 0.0, 0.25, 0.0], insert: [0.55, 0.0, 0.233, 0.0]}
  # the positioning device of Fig. 3 on feeder 2 (see pick-and-place.yaml)
  positioning-device: {approach: [0.40, -0.30, 0.34, 0.0], work: [0.40, -0.30, 0.24, 0.0],
                       touch: [0.40, -0.30, 0.278, 0.0]}
recovery_places:
  regrasp-after-calibration: positioning-device
root:
  id: assemble-peg
  operator: pick-and-place
  operands: {robot: robot-1, part: peg-1, from: feeder-1, to: base-1}
  resources: [robot-1, gripper-1]
  intended_effects:
    - [mated, peg-1, base-1]
  children:
    - id: pick-peg
      operator: pick
      operands: {robot: robot-1, part: peg-1, place: feeder-1, tool: gripper-1}
      resources: [robot-1, gripper-1]
      children:
        - {id: move-to-feeder, operator: move, operands: {robot: robot-1, from: home, to: feeder-1}}
        - {id: approach-grasp, operator: approach-grasp, operands: {robot: robot-1, part: peg-1, place: feeder-1, tool: gripper-1}}
        - {id: grasp, operator: grasp, operands: {robot: robot-1, part: peg-1, place: feeder-1, tool: gripper-1}}
        - {id: depart-feeder, operator: depart, operands: {robot: robot-1, place: feeder-1}}
    - id: mate-peg
      operator: mate
      operands: {robot: robot-1, part: peg-1, base: base-1}
      resources: [robot-1, gripper-1]
      children:
        - {id: transfer, operator: transfer, operands: {robot: robot-1, part: peg-1, from: feeder-1, to: base-1}, speed: 2.0}
        - {id: approach-ungrasp, operator: approach-ungrasp, operands: {robot: robot-1, part: peg-1, place: base-1}}
        - {id: peg-into-hole, operator: peg-into-hole, operands: {robot: robot-1, part: peg-1, base: base-1}}
        - {id: ungrasp, operator: ungrasp, operands: {robot: robot-1, part: peg-1, place: base-1}}
        - {id: depart-base, operator: depart, operands: {robot: robot-1, place: base-1}}
