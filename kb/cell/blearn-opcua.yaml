# The OPC UA mapping of the simulated B-LEARN cell, as `cellsup cell serve` serves it.
#
# The server's address space is generated from the cell model (frames.yaml,
# blearn.yaml); this file is the same mapping written out, so that it can be read
# and copied: per frame, the OPC UA node that backs each slot (read: an if-read
# demon, write: an if-write demon) and each method (call: the method node,
# object: the object it belongs to), and per controller server the method of each
# service. Bare node names are string node ids in the namespace given.
# docs/usage-opcua.md explains the format; generic-robot-opcua.yaml maps a real
# robot controller's server.
opcua:
  blearn-sim:
    doc: the simulated B-LEARN cell served by `cellsup cell serve` (generated from the cell model)
    namespace: urn:cellsup:blearn-sim
    frames:
      feeder_1:
        part_present: {read: feeder_1.part_present}
        stock: {read: feeder_1.stock}
        problem: {read: feeder_1.problem}
        feed: {call: feeder_1.feed, object: feeder_1}
      feeder_2:
        part_present: {read: feeder_2.part_present}
        stock: {read: feeder_2.stock}
        problem: {read: feeder_2.problem}
        feed: {call: feeder_2.feed, object: feeder_2}
      fixture_1:
        jig_present: {read: fixture_1.jig_present}
      ft_sensor_1:
        reading: {read: ft_sensor_1.reading}
        signal: {read: ft_sensor_1.signal}
      gripper_1:
        gripper_state: {read: gripper_1.gripper_state}
        grip: {call: gripper_1.grip, object: gripper_1}
      gripper_2:
        gripper_state: {read: gripper_2.gripper_state}
        grip: {call: gripper_2.grip, object: gripper_2}
      gripper_3:
        gripper_state: {read: gripper_3.gripper_state}
        grip: {call: gripper_3.grip, object: gripper_3}
      scara_1:
        current_position: {read: scara_1.current_position, write: scara_1.current_position}
      scara_ctrl_1:
        move_wc: {call: scara_ctrl_1.move_wc, object: scara_ctrl_1}
        move_jc: {call: scara_ctrl_1.move_jc, object: scara_ctrl_1}
        move_guarded: {call: scara_ctrl_1.move_guarded, object: scara_ctrl_1}
        hardhome: {call: scara_ctrl_1.hardhome, object: scara_ctrl_1}
        acceleration: {read: scara_ctrl_1.acceleration, write: scara_ctrl_1.acceleration}
        speed: {read: scara_ctrl_1.speed, write: scara_ctrl_1.speed}
        output: {read: scara_ctrl_1.output, write: scara_ctrl_1.output}
        robot_errors: {read: scara_ctrl_1.robot_errors}
      tool_magazine_1:
        tool_on_wrist: {read: tool_magazine_1.tool_on_wrist}
        exchange_tool: {call: tool_magazine_1.exchange_tool, object: tool_magazine_1}
      tool_place_1:
        tool_present: {read: tool_place_1.tool_present}
      tool_place_2:
        tool_present: {read: tool_place_2.tool_present}
      tool_place_3:
        tool_present: {read: tool_place_3.tool_present}
    services:
      low_level_monitor:
        CONSULT_SENSOR: {call: low_level_monitor.CONSULT_SENSOR, object: low_level_monitor}
        DEFINE_CONDITION: {call: low_level_monitor.DEFINE_CONDITION, object: low_level_monitor}
        DEFINE_PROFILE: {call: low_level_monitor.DEFINE_PROFILE, object: low_level_monitor}
        GET_BEHAVIOR: {call: low_level_monitor.GET_BEHAVIOR, object: low_level_monitor}
        MONITOR_PROFILE: {call: low_level_monitor.MONITOR_PROFILE, object: low_level_monitor}
        START_EVALUATION: {call: low_level_monitor.START_EVALUATION, object: low_level_monitor}
        STOP_EVALUATION: {call: low_level_monitor.STOP_EVALUATION, object: low_level_monitor}
      operational_server:
        FEED: {call: operational_server.FEED, object: operational_server}
        GET_ACCELERATION: {call: operational_server.GET_ACCELERATION, object: operational_server}
        GET_ERRORS: {call: operational_server.GET_ERRORS, object: operational_server}
        GET_OUTPUT: {call: operational_server.GET_OUTPUT, object: operational_server}
        GET_POSITION: {call: operational_server.GET_POSITION, object: operational_server}
        GET_SPEED: {call: operational_server.GET_SPEED, object: operational_server}
        GRIPPER: {call: operational_server.GRIPPER, object: operational_server}
        HARDHOME: {call: operational_server.HARDHOME, object: operational_server}
        MOVE_JC: {call: operational_server.MOVE_JC, object: operational_server}
        MOVE_WC: {call: operational_server.MOVE_WC, object: operational_server}
        READ_INPUT: {call: operational_server.READ_INPUT, object: operational_server}
        SET_ACCELERATION: {call: operational_server.SET_ACCELERATION, object: operational_server}
        SET_OUTPUT: {call: operational_server.SET_OUTPUT, object: operational_server}
        SET_SPEED: {call: operational_server.SET_SPEED, object: operational_server}
        TOOL_EXCHANGE: {call: operational_server.TOOL_EXCHANGE, object: operational_server}
    deviation: low_level_monitor.deviation
    diagnostics: cell.last_fault
