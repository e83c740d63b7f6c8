# expect: KB231 13
operators:
  approach-ungrasp:
    level: 1
    description: guarded approach with the part to its final position
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(at ?robot ?place)", "(holding ?robot ?part)"]
    add: ["(at-ungrasp ?robot ?part ?place)"]
    delete: []
    intended_effects: ["(at-ungrasp ?robot ?part ?place)"]
    profile: approach-ungrasp
    sensors: [gripper-state=clamping]
    recovery: [regrasp-after-calibration, no-such-strategy]
