# The error taxonomy (paper §II-3, Fig. 2 and Fig. 13; Fig. 18 for gripper regions).
#
# Three families, each the root of one tree: system faults (hardware, software
# and communications of the cell's resources), external exceptions (abnormal
# occurrences in the cell's environment) and execution failures (deviations of
# the world from the expected state, detected while executing). `level` is the
# detail of a node: 0 for a family root, parent's level + 1 below it, so a
# diagnosis is reported at the depth the evidence supports:
#   deviation-detected (1) < approach-ungrasp-failure (2) < front-collision (3) + part-moved (2)
#
# `attributes` are the classification attribute values (kb/domains/*.yaml) that
# identify a node; a list gives alternatives, one per domain vocabulary (the
# paper's Approach-Ungrasp says collision_type=front where Approach-Grasp says
# failure_type=fr_collision). A SKIL classification maps to the deepest nodes
# whose attributes all hold.
nodes:
  # ------------------------------------------------------------------ system faults
  system-fault:
    level: 0
    label: system fault
    description: abnormal occurrence in the hardware, software or communications of an assembly resource
  controller-fault:
    parent: system-fault
    level: 1
    label: controller fault
    description: the robot controller does not execute commands as expected
  controller-not-answering:
    parent: controller-fault
    level: 2
    label: controller not answering
    description: a request to the operational server got no answer within its timeout
  controller-late:
    parent: controller-fault
    level: 2
    label: controller late
    description: the controller answers, but after its deadline, so motion increments and samples arrive late
  robot-error-reported:
    parent: controller-fault
    level: 2
    label: robot error reported
    description: the controller reported a robot error (joint limit, unreachable position, emergency stop)
  communication-fault:
    parent: system-fault
    level: 1
    label: communication fault
    description: the link between the supervisor and a resource's server failed
  connection-lost:
    parent: communication-fault
    level: 2
    label: connection lost
    description: the connection to the operational server or the low-level monitor was lost
  sensor-fault:
    parent: system-fault
    level: 1
    label: sensor fault
    description: a sensor gives readings that do not reflect the world
  ft-sensor-fault:
    parent: sensor-fault
    level: 2
    label: force/torque sensor fault
    description: the wrist force/torque signal is unusable
  ft-dropout:
    parent: ft-sensor-fault
    level: 3
    label: force/torque dropout
    description: force/torque samples are missing from the trace
  ft-frozen:
    parent: ft-sensor-fault
    level: 3
    label: force/torque frozen
    description: the force/torque signal repeats the same value while the robot moves
  ft-saturated:
    parent: ft-sensor-fault
    level: 3
    label: force/torque saturated
    description: the force/torque signal sits at the sensor's range limit
  ft-nan:
    parent: ft-sensor-fault
    level: 3
    label: force/torque not a number
    description: the force/torque server delivers non-numeric samples
  discrete-sensor-stuck:
    parent: sensor-fault
    level: 2
    label: discrete sensor stuck
    description: a discrete sensor (gripper, feeder, tool magazine, jig) keeps one value whatever happens
  gripper-fault:
    parent: system-fault
    level: 1
    label: gripper fault
    description: the gripper does not open, close or hold as commanded
  gripper-does-not-close:
    parent: gripper-fault
    level: 2
    label: gripper does not close
    description: the gripper stays open after a close command
  gripper-does-not-open:
    parent: gripper-fault
    level: 2
    label: gripper does not open
    description: the gripper stays closed after an open command, so the part is not released
  gripper-weak-grip:
    parent: gripper-fault
    level: 2
    label: weak grip
    description: the gripper closes but clamps with too little force to hold the part firmly
  feeder-faulty:
    parent: system-fault
    level: 1
    label: feeder faulty
    description: the feeder reports a problem and does not present parts
  # ------------------------------------------------------------ external exceptions
  external-exception:
    level: 0
    label: external exception
    description: abnormal occurrence in the cell environment that may cause execution failures
  unexpected-object:
    parent: external-exception
    level: 1
    label: unexpected object
    description: an object that the world model does not know is in the robot's path
  unexpected-moving-object:
    parent: unexpected-object
    level: 2
    label: unexpected moving object
    description: an unexpected object moving across the robot's path
  unexpected-stopped-object:
    parent: unexpected-object
    level: 2
    label: unexpected stopped object
    description: an unexpected object standing still in the robot's path
  misplaced-part:
    parent: external-exception
    level: 1
    label: misplaced part
    description: a part is not where the world model says it is
  defective-part:
    parent: external-exception
    level: 1
    label: defective part
    description: a part whose shape or size is out of tolerance
  wrong-tool-attached:
    parent: external-exception
    level: 1
    label: wrong tool attached
    description: the tool on the robot is not the one the operation needs
  tool-missing-in-magazine:
    parent: external-exception
    level: 1
    label: tool missing in magazine
    description: a tool the plan needs is not in its magazine slot
  feeder-empty:
    parent: external-exception
    level: 1
    label: feeder empty
    description: the feeder has run out of parts
  jig-missing:
    parent: external-exception
    level: 1
    label: jig missing
    description: the assembly jig is not at its place
  # -------------------------------------------------------------- execution failures
  execution-failure:
    level: 0
    label: execution failure
    description: deviation of the world from the expected state, detected while executing an action
  deviation-detected:
    parent: execution-failure
    level: 1
    label: deviation detected
    description: continuous monitoring found the sensory profile outside its nominal band (least detailed diagnosis)
    attributes: {behavior: failure}
  approach-grasp-failure:
    parent: deviation-detected
    level: 2
    label: approach-grasp failure
    description: deviation while approaching the grasp position
  approach-ungrasp-failure:
    parent: deviation-detected
    level: 2
    label: approach-ungrasp failure
    description: deviation while approaching the final (ungrasp) position with the part
  transfer-failure:
    parent: deviation-detected
    level: 2
    label: transfer failure
    description: deviation while carrying the part between positions
  move-failure:
    parent: deviation-detected
    level: 2
    label: move failure
    description: deviation during a free move of the robot
  depart-failure:
    parent: deviation-detected
    level: 2
    label: depart failure
    description: deviation while departing from a grasp or ungrasp position
  peg-into-hole-failure:
    parent: deviation-detected
    level: 2
    label: peg-into-hole failure
    description: deviation while inserting the part into its hole
  pick-failure:
    parent: deviation-detected
    level: 2
    label: pick failure
    description: the pick operation failed (gross diagnosis at the operation level)
  place-failure:
    parent: deviation-detected
    level: 2
    label: place failure
    description: the place operation failed (gross diagnosis at the operation level)
  mate-failure:
    parent: deviation-detected
    level: 2
    label: mate failure
    description: the mate operation failed (gross diagnosis at the operation level)
  collision:
    parent: deviation-detected
    level: 2
    label: collision
    description: the robot, its tool or the part it holds hit something
    attributes: [{failure_type: collision}, {failure_type: fr_collision}]
  collision-in-part:
    parent: collision
    level: 3
    label: collision in part
    description: the part held by the gripper hit an object
    attributes: [{failure_type: collision, collision_type: part}, {failure_type: collision, affected_body: part}]
  collision-in-tool:
    parent: collision
    level: 3
    label: collision in tool
    description: the tool (gripper body, tubes or fingers) hit an object
    attributes: [{failure_type: collision, collision_type: tool}, {failure_type: collision, affected_body: tool}]
  collision-in-tool-front:
    parent: collision-in-tool
    level: 4
    label: collision in front of tool
    description: the front side of the gripper body hit an object (Fig. 18)
    attributes: {failure_type: collision, affected_body: tool, tool_region: front}
  collision-in-tool-left:
    parent: collision-in-tool
    level: 4
    label: collision at left of tool
    description: the left side of the gripper body hit an object (Fig. 18)
    attributes: {failure_type: collision, affected_body: tool, tool_region: left}
  collision-in-tool-right:
    parent: collision-in-tool
    level: 4
    label: collision at right of tool
    description: the right side of the gripper body hit an object (Fig. 18)
    attributes: {failure_type: collision, affected_body: tool, tool_region: right}
  collision-in-tool-back:
    parent: collision-in-tool
    level: 4
    label: collision at back of tool
    description: the back side of the gripper body hit an object (Fig. 18)
    attributes: {failure_type: collision, affected_body: tool, tool_region: back}
  collision-in-tool-bottom:
    parent: collision-in-tool
    level: 4
    label: collision at bottom of tool
    description: the bottom of the gripper body hit an object (Fig. 18)
    attributes: {failure_type: collision, affected_body: tool, tool_region: bottom}
  collision-in-tool-bottom-front:
    parent: collision-in-tool-bottom
    level: 5
    label: collision at bottom front of tool
    description: the front part of the gripper's bottom hit an object
    attributes: {failure_type: collision, affected_body: tool, tool_region: bottom, bottom_subregion: front}
  collision-in-tool-bottom-middle:
    parent: collision-in-tool-bottom
    level: 5
    label: collision at bottom middle of tool
    description: the middle of the gripper's bottom hit an object
    attributes: {failure_type: collision, affected_body: tool, tool_region: bottom, bottom_subregion: middle}
  collision-in-tool-bottom-back:
    parent: collision-in-tool-bottom
    level: 5
    label: collision at bottom back of tool
    description: the back part of the gripper's bottom hit an object
    attributes: {failure_type: collision, affected_body: tool, tool_region: bottom, bottom_subregion: back}
  collision-in-tool-tubes:
    parent: collision-in-tool
    level: 4
    label: collision in tool tubes
    description: the gripper's air tubes hit an object
    attributes: {failure_type: collision, affected_body: tool_tubes}
  collision-in-fingers:
    parent: collision-in-tool
    level: 4
    label: collision in fingers
    description: a gripper finger hit an object
    attributes: {failure_type: collision, affected_body: fingers}
  collision-in-left-finger:
    parent: collision-in-fingers
    level: 5
    label: collision in left finger
    description: the left finger hit an object
    attributes: {failure_type: collision, affected_body: fingers, fingers_region: left}
  collision-in-right-finger:
    parent: collision-in-fingers
    level: 5
    label: collision in right finger
    description: the right finger hit an object
    attributes: {failure_type: collision, affected_body: fingers, fingers_region: right}
  collision-in-both-fingers:
    parent: collision-in-fingers
    level: 5
    label: collision in both fingers
    description: both fingers hit an object
    attributes: {failure_type: collision, affected_body: fingers, fingers_region: both}
  front-collision:
    parent: collision
    level: 3
    label: front collision
    description: head-on collision in the direction of motion
    attributes: [{failure_type: collision, collision_type: front}, {failure_type: fr_collision}]
  obstruction:
    parent: deviation-detected
    level: 2
    label: obstruction
    description: the motion is blocked by an object before reaching its goal
    attributes: {failure_type: obstruction}
  part-moved:
    parent: deviation-detected
    level: 2
    label: part moved
    description: the part is still held but moved in the gripper
    attributes: {part_status: moved}
  part-slightly-moved:
    parent: part-moved
    level: 3
    label: part slightly moved
    description: the part moved in the gripper within what a regrasp after calibration can correct
  part-lost:
    parent: deviation-detected
    level: 2
    label: part lost
    description: the part fell from the gripper
    attributes: {part_status: lost}
  part-slippage:
    parent: deviation-detected
    level: 2
    label: part slippage
    description: the part slides in the gripper during motion
  discrete-check-failed:
    parent: execution-failure
    level: 1
    label: discrete check failed
    description: discrete monitoring found a precondition or an intended effect not confirmed by the sensors
  precondition-not-met:
    parent: discrete-check-failed
    level: 2
    label: precondition not met
    description: before execution, a precondition of the operator does not hold in the world model
  intended-effect-not-achieved:
    parent: discrete-check-failed
    level: 2
    label: intended effect not achieved
    description: after execution, the sensors do not confirm the operator's intended effect (Fig. 1)
  part-missing:
    parent: discrete-check-failed
    level: 2
    label: part missing
    description: no part at the location where one is expected (feeder, jig, gripper)
  part-not-grasped:
    parent: intended-effect-not-achieved
    level: 3
    label: part not grasped
    description: after a grasp, the gripper is not clamping a part
  part-not-released:
    parent: intended-effect-not-achieved
    level: 3
    label: part not released
    description: after an ungrasp, the gripper still clamps the part
  operation-aborted:
    parent: intended-effect-not-achieved
    level: 3
    label: operation aborted
    description: the operation did not run to its end, so none of its effects can be assumed
