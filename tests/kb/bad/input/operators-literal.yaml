# expect: KB238 7
operators:
  approach-ungrasp:
    level: 1
    description: guarded approach with the part to its final position
    parameters: ["?robot", "?part", "?place"]
    preconditions: ["(at ?robot ?place", "(holding ?robot ?part)"]
    add: []
    delete: []
    intended_effects: ["(at-ungrasp ?robot ?part ?place)"]
    profile: approach-ungrasp
    recovery: []
