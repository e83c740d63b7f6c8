# STRIPS-style operators at the three plan levels of Fig. 17 (1 primitive,
# 2 operation, 3 task), and the recovery strategies they may call.
#
# Literals are written as CLIPS-like lists: (holding ?robot ?part); a negative
# precondition or intended effect is (not (holding ?robot ?part)). Every
# variable must be a parameter of the operator.
# intended_effects: what the monitor confirms after execution (Fig. 1): the
#   part of the add/delete effects the planner chose the operator for.
# sensors: discrete readings (kb/sensors.yaml) expected after success; a value
#   may be a parameter (tool-attached=?tool).
# A precondition (sensor NAME VALUE) is a discrete reading that must hold before
#   the node runs; it is read through the frames just before the check (Fig. 1),
#   not taken from the world model: the tool on the flange, a part in the feeder.
# profile: the nominal force/torque band watched during the motion (trained
#   per operation), null when the operator has no monitored motion.
# recovery: strategy names, tried in order; when none applies the failure goes
#   up to the parent plan node (§II-4).
# children: the decomposition of a level 2 or 3 operator, in execution order.
strategies:
  regrasp-after-calibration:
    description: >-
      place the part in the positioning device, calibrate its position and
      grasp it again (the recovery of Fig. 3)
    handles: [part-moved]
    steps: [transfer, approach-ungrasp, ungrasp, depart, calibrate-position, approach-grasp, grasp, depart]
  repick-from-feeder:
    description: take a new part from the feeder and carry on with the plan
    handles: [part-lost, part-not-grasped]
    steps: [depart, feed-part, pick]
  retract-wait-retry:
    description: retract along the approach direction, wait for the path to clear, retry the operation once
    handles: [collision, obstruction, operation-aborted]
    steps: [depart]
  retract-ask-operator:
    description: retract to a safe position and ask the operator to clear the cell before going on
    handles: [collision, obstruction, part-lost, deviation-detected]
    steps: [depart]
  exchange-tool:
    description: put the attached tool back in the magazine and take the one the operation needs
    handles: [wrong-tool-attached, precondition-not-met]
    steps: [exchange-tool]
  wait-for-feeder:
    description: ask the feeder for a part and wait until one is presented
    handles: [part-missing, feeder-empty]
    steps: [feed-part]
  ask-operator:
    description: stop and ask the operator to repair the situation (the last resort at any level)
    handles: [execution-failure, external-exception, system-fault]
    steps: []

operators:
  # ---------------------------------------------------------------- level 1: primitives
  move:
    level: 1
    description: free motion of the robot between two positions, gripper empty or not
    parameters: ["?robot", "?from", "?to"]
    preconditions: ["(at ?robot ?from)"]
    add: ["(at ?robot ?to)"]
    delete: ["(at ?robot ?from)"]
    intended_effects: ["(at ?robot ?to)"]
    profile: move
    recovery: [retract-wait-retry, retract-ask-operator]
  approach-grasp:
    level: 1
    description: guarded approach from above the part to the grasp position
    parameters: ["?robot", "?part", "?place", "?tool"]
    preconditions: ["(at ?robot ?place)", "(part-at ?part ?place)", "(gripper-empty ?robot)",
                    "(sensor tool-attached ?tool)", "(sensor part-in-feeder true)"]
    add: ["(at-grasp ?robot ?part)"]
    delete: []
    intended_effects: ["(at-grasp ?robot ?part)"]
    profile: approach-grasp
    sensors: [gripper-state=open]
    recovery: [retract-wait-retry, retract-ask-operator, repick-from-feeder]
  grasp:
    level: 1
    description: close the gripper on the part
    parameters: ["?robot", "?part", "?place", "?tool"]
    preconditions: ["(at-grasp ?robot ?part)", "(gripper-empty ?robot)", "(sensor tool-attached ?tool)"]
    add: ["(holding ?robot ?part)"]
    delete: ["(gripper-empty ?robot)", "(part-at ?part ?place)"]
    intended_effects: ["(holding ?robot ?part)"]
    profile: null
    sensors: [gripper-state=clamping]
    recovery: [repick-from-feeder, wait-for-feeder, ask-operator]
  depart:
    level: 1
    description: guarded retreat from a grasp or ungrasp position back to the approach point
    parameters: ["?robot", "?place"]
    preconditions: []
    add: ["(at ?robot ?place)"]
    delete: []
    intended_effects: ["(at ?robot ?place)"]
    profile: depart
    recovery: [retract-ask-operator]
  transfer:
    level: 1
    description: carry the grasped part from one position to another
    parameters: ["?robot", "?part", "?from", "?to"]
    preconditions: ["(at ?robot ?from)", "(holding ?robot ?part)"]
    add: ["(at ?robot ?to)"]
    delete: ["(at ?robot ?from)"]
    intended_effects: ["(at ?robot ?to)", "(holding ?robot ?part)"]
    profile: transfer
    sensors: [gripper-state=clamping]
    recovery: [regrasp-after-calibration, repick-from-feeder, retract-wait-retry, retract-ask-operator]
  approach-ungrasp:
    level: 1
    description: guarded approach with the part to its final position
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(at ?robot ?place)", "(holding ?robot ?part)", "(sensor jig-present true)"]
    add: ["(at-ungrasp ?robot ?part ?place)"]
    delete: []
    intended_effects: ["(at-ungrasp ?robot ?part ?place)", "(holding ?robot ?part)"]
    profile: approach-ungrasp
    sensors: [gripper-state=clamping]
    recovery: [regrasp-after-calibration, repick-from-feeder, retract-wait-retry, retract-ask-operator]
  ungrasp:
    level: 1
    description: open the gripper and release the part at its final position
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(at-ungrasp ?robot ?part ?place)", "(holding ?robot ?part)"]
    add: ["(part-at ?part ?place)", "(gripper-empty ?robot)"]
    delete: ["(holding ?robot ?part)", "(at-ungrasp ?robot ?part ?place)"]
    intended_effects: ["(part-at ?part ?place)", "(not (holding ?robot ?part))"]
    profile: null
    sensors: [gripper-state=open]
    recovery: [ask-operator]
  peg-into-hole:
    level: 1
    description: compliant insertion of the held part into a hole of the base part
    parameters: ["?robot", "?part", "?base"]
    preconditions: ["(at-ungrasp ?robot ?part ?base)", "(holding ?robot ?part)"]
    add: ["(inserted ?part ?base)"]
    delete: []
    intended_effects: ["(inserted ?part ?base)"]
    profile: peg-into-hole
    sensors: [gripper-state=clamping, jig-present=true]
    recovery: [retract-wait-retry, regrasp-after-calibration, retract-ask-operator]
  exchange-tool:
    level: 1
    description: leave the attached tool in its magazine slot and take another one (the robot goes to the magazine)
    parameters: ["?robot", "?old", "?new"]
    preconditions: ["(tool-on ?robot ?old)", "(tool-in-magazine ?new)", "(gripper-empty ?robot)"]
    add: ["(tool-on ?robot ?new)", "(tool-in-magazine ?old)", "(at ?robot tool-magazine)"]
    delete: ["(tool-on ?robot ?old)", "(tool-in-magazine ?new)"]
    intended_effects: ["(tool-on ?robot ?new)"]
    profile: null
    sensors: ["tool-attached=?new"]
    recovery: [ask-operator]
  feed-part:
    level: 1
    description: the feeder presents a part at its pick position
    parameters: ["?feeder", "?part"]
    preconditions: ["(feeder-stocked ?feeder)"]
    add: ["(part-at ?part ?feeder)"]
    delete: []
    intended_effects: ["(part-at ?part ?feeder)"]
    profile: null
    sensors: [part-in-feeder=true, feeder-problem=false]
    recovery: [wait-for-feeder, ask-operator]
  calibrate-position:
    level: 1
    description: >-
      measure where the part lies in a positioning device by touching its top
      with the closed fingers (the calibration of Fig. 3); the grasp that
      follows goes to the measured pose
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(part-at ?part ?place)", "(gripper-empty ?robot)"]
    add: ["(calibrated ?part ?place)"]
    delete: []
    intended_effects: ["(calibrated ?part ?place)"]
    profile: null
    sensors: [gripper-state=open]
    recovery: [ask-operator]
  # ---------------------------------------------------------------- level 2: operations
  pick:
    level: 2
    description: take a part from where it lies
    parameters: ["?robot", "?part", "?place", "?tool"]
    preconditions: ["(part-at ?part ?place)", "(gripper-empty ?robot)", "(sensor tool-attached ?tool)"]
    add: ["(holding ?robot ?part)"]
    delete: ["(part-at ?part ?place)", "(gripper-empty ?robot)"]
    intended_effects: ["(holding ?robot ?part)"]
    profile: null
    sensors: [gripper-state=clamping]
    recovery: [repick-from-feeder, wait-for-feeder, exchange-tool, ask-operator]
    children: [move, approach-grasp, grasp, depart]
  place:
    level: 2
    description: carry the held part to a place and leave it there
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(holding ?robot ?part)", "(sensor jig-present true)"]
    add: ["(part-at ?part ?place)", "(gripper-empty ?robot)"]
    delete: ["(holding ?robot ?part)"]
    intended_effects: ["(part-at ?part ?place)"]
    profile: null
    sensors: [gripper-state=open]
    recovery: [regrasp-after-calibration, repick-from-feeder, ask-operator]
    children: [transfer, approach-ungrasp, ungrasp, depart]
  mate:
    level: 2
    description: insert the held part into the base part and release it
    parameters: ["?robot", "?part", "?base"]
    preconditions: ["(holding ?robot ?part)", "(base-ready ?base)"]
    add: ["(mated ?part ?base)", "(gripper-empty ?robot)"]
    delete: ["(holding ?robot ?part)"]
    intended_effects: ["(mated ?part ?base)"]
    profile: null
    sensors: [gripper-state=open, jig-present=true]
    recovery: [retract-wait-retry, ask-operator]
    children: [transfer, approach-ungrasp, peg-into-hole, ungrasp, depart]
  # ---------------------------------------------------------------- level 3: task
  pick-and-place:
    level: 3
    description: the <<Pick and Place>> macro-operation of Fig. 17
    parameters: ["?robot", "?part", "?from", "?to"]
    preconditions: ["(part-at ?part ?from)", "(gripper-empty ?robot)"]
    add: ["(part-at ?part ?to)"]
    delete: ["(part-at ?part ?from)"]
    intended_effects: ["(part-at ?part ?to)"]
    profile: null
    recovery: [ask-operator]
    children: [pick, place]
