# Discrete sensors of the B-LEARN cell (paper §V-A), two signal-health
# readings the low-level monitor and the operational server derive, and two
# readings the supervisor derives: from the force trace of the hold after a stop, and
# from its world model (a held part's position made unsure by a collision). Causal-link
# evidence and operator sensor checks may only name these sensors and values.
# They reach CLIPS as (sensor (name N) (value V)) facts.
# Nominal readings: what an operator lists under `sensors` in operators.yaml is
# nominal during that operation; a sensor no operator names reads its first
# value here when nothing is wrong (ft-signal=ok, controller=ok, feeder-stock=true).
sensors:
  gripper-state:
    values: [open, closed, clamping]
    description: gripper fingers open, closed on nothing, or clamping (holding a part)
  part-in-feeder:
    values: ["true", "false"]
    description: a part waits at the feeder's pick position
  feeder-stock:
    values: ["true", "false"]
    description: the feeder still has parts in stock
  feeder-problem:
    values: ["true", "false"]
    description: the feeder reports a fault
  tool-attached:
    values: [none, gripper-1, gripper-2, gripper-3]
    description: which tool is on the robot flange
  tool-in-place-1:
    values: ["true", "false"]
    description: tool 1 sits in its magazine slot
  tool-in-place-2:
    values: ["true", "false"]
    description: tool 2 sits in its magazine slot
  tool-in-place-3:
    values: ["true", "false"]
    description: tool 3 sits in its magazine slot
  jig-present:
    values: ["true", "false"]
    description: the assembly jig (fixture) is at its place
  ft-signal:
    values: [ok, dropout, frozen, saturated, nan]
    description: health of the wrist force/torque signal, judged by the low-level monitor
  controller:
    values: [ok, timeout, late, disconnected]
    description: health of the robot controller link, judged by the operational server
  contact-motion:
    values: [none, still, moving]
    description: after a stop, with the arm held still, whether what it touched stands still (a steady push back along the motion) or moves (a push from the side, or one that keeps changing); none without a contact
  part-position:
    values: [known, unsure]
    description: where the held part sits in the fingers; unsure after a collision while carrying it that no part strategy (regrasp, repick) put right, until the part is let go or grasped anew (derived by the supervisor's world model)
