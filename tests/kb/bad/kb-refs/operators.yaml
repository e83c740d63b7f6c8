strategies:
  ask-operator:
    description: ask
    handles: [execution-failure, system-failure]
    steps: [wait]
operators:
  grasp:
    level: 1
    parameters: ["?robot", "?part"]
    preconditions: ["(gripper-empty ?robot)"]
    add: ["(holding ?robot ?part)"]
    delete: ["(gripper-empty ?robot)"]
    intended_effects: ["(holding ?robot ?prt)", "(part-at ?part table)"]
    profile: null
    sensors: [gripper-state=clamped]
    recovery: [ask-operator, regrasp]
    children: [move]
  pick:
    level: 2
    parameters: [?robot, "?part"]
    preconditions: ["holding ?robot"]
    add: []
    delete: []
    intended_effects: []
    recovery: []
    children: [grasp, approach]
  pick-and-place:
    level: 3
    parameters: []
    preconditions: []
    add: []
    delete: []
    intended_effects: []
    recovery: []
  nest:
    level: 1
    parameters: []
    preconditions: []
    add: []
    delete: []
    intended_effects: []
    recovery: []
  top:
    level: 2
    parameters: []
    preconditions: []
    add: []
    delete: []
    intended_effects: []
    recovery: []
    children: [pick-and-place]
