# Generic frames and relations of the cell model (paper §III-B, Figs. 6-10).
#
# Each entry under `frames:` is a frame. `is_a` names its parent(s); `doc` says
# what it is; every other key is a slot. A slot is either a plain value (a
# scalar, a list, or a mapping without facet keys) or a mapping of facets:
# value, default, if_read, if_write, method, doc. A demon (if_read/if_write)
# and a method name a server (declared under `servers:`) and a service of it.
# A frame that is_a `relation` declares a relation (type, inverse_relation,
# inherits: inclusion(slot, ...)); a slot named after a relation links frames.
servers: [operational_server, low_level_monitor]

frames:
  relation:
    doc: root of the user-defined relations
    type: intransitive

  connected_from:
    is_a: relation
    doc: links a cell to the entities performing its input activities (Fig. 6)
    inverse_relation: feeds
  connected_to:
    is_a: relation
    doc: links a cell to the entities performing its output activities (Fig. 6)
    inverse_relation: output_of
  processor:
    is_a: relation
    doc: links a cell to the agent performing its transforming actions (Fig. 6)
    inverse_relation: processor_of
  plays:
    is_a: relation
    doc: associates an agent with its role (Fig. 9)
    type: intransitive
    inherits: inclusion(main_attributes)
    inverse_relation: played_by
  supported_by:
    is_a: relation
    doc: associates an agent with its intrinsic properties, its component (Fig. 9)
    type: intransitive
    inherits: inclusion(component_attributes)
    inverse_relation: performs
  controlled_by:
    is_a: relation
    doc: links a component to the model of its controller (Figs. 8 and 10)
    type: intransitive
    inherits: inclusion(move_wc, move_jc, hardhome, move_guarded, acceleration, speed, output, robot_errors)
    inverse_relation: controls
  located_in:
    is_a: relation
    doc: where a resource sits; a tool in a place of the magazine in the cell is in the cell
    type: transitive
    inverse_relation: contains

  # -- structure (Fig. 6) ------------------------------------------------------
  cell:
    doc: a composite entity performing some transformation, movement or storage of parts
    base_coordinate_system: null
    processable_products: []
    input_parts: []
  Assembly-Cell:
    is_a: cell
    doc: a cell specialised in assembly
    val_inp_ag: [buffer, gravit_feeder, index_table, agv, conveyor]
    val_out_ag: [conveyor, agv, buffer, index_table]
    val_proc_ag: [robot]

  # -- agents, roles, components (Figs. 7 and 9) ------------------------------
  agent:
    doc: a component playing a role in a context, extended by auxiliary resources
  role:
    doc: the behaviour expected of an agent in a context
  manufacturing_component:
    doc: a context-independent model of a resource
  controller:
    doc: the model of a controller; its methods and demons talk to the controller's server
  assembly_robot:
    is_a: agent
    doc: a robot agent in an assembly context (Fig. 9)
  assembly_role:
    is_a: role
    doc: what an assembly context expects of a robot (Fig. 9)
    tools_domain: [grippers, screwdriver]
    aux_res_domain: [buffers]
    force_sensor: null
    current_tool: null
    available_tools: []
    assembly_device: null
    main_attributes: [force_sensor, current_tool, available_tools, assembly_device]
    component_attributes: [base_coordinate_system, controlled_by, current_position]
  robot_component:
    is_a: manufacturing_component
    doc: a robot, its static and dynamic characteristics (Fig. 10)
    base_coordinate_system: null
    applications: [assembly, gluing]
    current_position:
      doc: the tool mount point [x, y, z, q] (m, rad); read asks the controller, write moves the robot
      if_read: {server: operational_server, service: GET_POSITION}
      if_write: {server: operational_server, service: MOVE_WC, params: {target: $value}}
  robot_ctrl_component:
    is_a: controller
    doc: the robot controller's model; virtualises the controller (Fig. 10)
    move_wc:
      doc: move to world coordinates, guarded by the low-level monitor
      method: {server: operational_server, service: MOVE_WC, args: [x, y, z, q]}
    move_jc:
      doc: move to joint coordinates
      method: {server: operational_server, service: MOVE_JC, args: [m1, m2, m3, m4]}
    move_guarded:
      doc: move in increments until a condition of the low-level monitor holds
      method: {server: operational_server, service: MOVE_WC, args: [x, y, z, q, until]}
    hardhome:
      doc: move to the hardware home position
      method: {server: operational_server, service: HARDHOME}
    acceleration:
      if_read: {server: operational_server, service: GET_ACCELERATION}
      if_write: {server: operational_server, service: SET_ACCELERATION}
    speed:
      if_read: {server: operational_server, service: GET_SPEED}
      if_write: {server: operational_server, service: SET_SPEED}
    output:
      doc: the controller's digital output byte
      if_read: {server: operational_server, service: GET_OUTPUT}
      if_write: {server: operational_server, service: SET_OUTPUT}
    robot_errors:
      doc: error reports of the robot controller (TP emulator)
      if_read: {server: operational_server, service: GET_ERRORS}

  # -- auxiliary resources of the B-LEARN cell (§V-A) --------------------------
  tool:
    is_a: manufacturing_component
    doc: a tool the robot can attach
  gripper:
    is_a: tool
    doc: a parallel gripper with an open/closed/clamping sensor
    gripper_state:
      doc: open, closed or clamping (clamping = holding a part)
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: gripper-state, device: $frame}}
    grip:
      doc: open or close the gripper
      method: {server: operational_server, service: GRIPPER, args: [command], params: {device: $frame}}
  tool_magazine:
    is_a: manufacturing_component
    doc: holds the tools not in use; exchanges the tool on the wrist
    tool_on_wrist:
      doc: which tool is attached (none, gripper-1 ...)
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: tool-attached}}
    exchange_tool:
      method: {server: operational_server, service: TOOL_EXCHANGE, args: [tool]}
  tool_place:
    is_a: manufacturing_component
    doc: one place of the tool magazine, with a tool presence sensor
    tool_present:
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: tool-in-place, device: $frame}}
  feeder:
    is_a: manufacturing_component
    doc: a special-purpose feeder with part presence, stock and problem sensors
    part_present:
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: part-in-feeder, device: $frame}}
    stock:
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: feeder-stock, device: $frame}}
    problem:
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: feeder-problem, device: $frame}}
    feed:
      doc: present the next part
      method: {server: operational_server, service: FEED, params: {device: $frame}}
  fixture:
    is_a: manufacturing_component
    doc: where assembly operations are done; detects the jig
    jig_present:
      if_read: {server: operational_server, service: READ_INPUT, params: {sensor: jig-present, device: $frame}}
  jig:
    is_a: manufacturing_component
    doc: holds the assembly in the fixture
  ft_sensor:
    is_a: manufacturing_component
    doc: six-axis force/torque sensor between flange and tool (N, N·m)
    reading:
      doc: one sample [Fx, Fy, Fz, Tx, Ty, Tz]
      if_read: {server: low_level_monitor, service: CONSULT_SENSOR, params: {sensor: ft}}
    signal:
      doc: ok, dropout, frozen, saturated or nan
      if_read: {server: low_level_monitor, service: CONSULT_SENSOR, params: {sensor: ft-signal}}
  named_position:
    doc: a taught position of the tool mount point [x, y, z, q] in the cell frame (m, rad)
