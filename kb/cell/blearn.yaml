# The B-LEARN assembly cell (paper §V-A, Fig. 16): one SCARA robot, three
# grippers, a tool magazine with tool exchange, two feeders, a fixture with a
# jig, a force/torque sensor in the wrist. Frames here are instances of the
# generic frames of frames.yaml. Positions are of the tool mount point
# [x, y, z, q] in the cell frame (m, rad), taught on the simulated cell.
frames:
  blearn_cell:
    is_a: Assembly-Cell
    doc: the B-LEARN assembly cell
    base_coordinate_system: [0.0, 0.0, 0.0]
    processable_products: [peg-assembly]
    input_parts: [part-1]
    connected_from: [feeder_1, feeder_2]
    processor: blearn_robot
    connected_to: [fixture_1]

  blearn_robot:
    is_a: assembly_robot
    doc: the SCARA robot playing the assembly role
    plays: blearn_assembly_role
    supported_by: scara_1

  blearn_assembly_role:
    is_a: assembly_role
    force_sensor: ft_sensor_1
    current_tool: gripper_1
    available_tools: [gripper_1, gripper_2, gripper_3]
    assembly_device: fixture_1

  scara_1:
    is_a: robot_component
    doc: the SCARA robot (two revolute arm joints, vertical quill, revolute wrist)
    base_coordinate_system: [0.0, 0.0, 0.0]
    controlled_by: scara_ctrl_1

  scara_ctrl_1:
    is_a: robot_ctrl_component
    doc: the robot controller behind the operational server (TP emulator + adaptation layer)

  ft_sensor_1:
    is_a: ft_sensor
    located_in: scara_1

  tool_magazine_1:
    is_a: tool_magazine
    located_in: blearn_cell
  tool_place_1: {is_a: tool_place, located_in: tool_magazine_1, index: 1}
  tool_place_2: {is_a: tool_place, located_in: tool_magazine_1, index: 2}
  tool_place_3: {is_a: tool_place, located_in: tool_magazine_1, index: 3}
  gripper_1: {is_a: gripper, doc: gripper for the peg parts, device_name: gripper-1, home_place: tool_place_1}
  gripper_2: {is_a: gripper, doc: wide gripper, device_name: gripper-2, home_place: tool_place_2}
  gripper_3: {is_a: gripper, doc: long-finger gripper, device_name: gripper-3, home_place: tool_place_3}

  feeder_1: {is_a: feeder, located_in: blearn_cell}
  feeder_2: {is_a: feeder, located_in: blearn_cell}
  fixture_1: {is_a: fixture, located_in: blearn_cell}
  jig_1: {is_a: jig, located_in: fixture_1}

  home: {is_a: named_position, value: [0.30, 0.0, 0.40, 0.0]}
  above_feeder_1: {is_a: named_position, value: [0.40, 0.30, 0.34, 0.0], doc: start of approach-grasp}
  grasp_feeder_1: {is_a: named_position, value: [0.40, 0.30, 0.24, 0.0], doc: finger tips 1 cm above the feeder top}
  transfer_start: {is_a: named_position, value: [0.40, 0.30, 0.36, 0.0], doc: start of transfer (safe height)}
  transfer_end: {is_a: named_position, value: [0.55, 0.0, 0.36, 0.0], doc: end of transfer, above the fixture}
  above_fixture_1: {is_a: named_position, value: [0.55, 0.0, 0.333, 0.0], doc: start of approach-ungrasp}
  ungrasp_fixture_1: {is_a: named_position, value: [0.55, 0.0, 0.233, 0.0], doc: part 3 mm above the jig floor}
