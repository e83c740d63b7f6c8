# Cause -> effect links between taxonomy nodes (paper Fig. 2 and Fig. 13).
#
# Execution failures are typically caused by system faults, external
# exceptions or earlier execution failures, and errors of each family may
# cause each other (§II-3). Links are given at several levels of the taxonomy:
# a link from a general node (unexpected-object -> collision) holds for its
# refinements unless a more specific link says more.
#
# weight: prior plausibility of the link in (0, 1], before any evidence.
# supports / excludes: discrete sensor readings (kb/sensors.yaml) that make the
# link more plausible, or rule it out, in the situation being explained.
# Evidence must discriminate: a reading that also holds when nothing went
# wrong (gripper-state=clamping while a part is carried, jig-present=true) is
# no evidence for a cause and is never listed under supports; such a link
# ranks by its prior weight alone, and its discrimination, if any, is in
# excludes (tests/kb/test_causal_evidence.py checks this against the nominal
# readings of every operator in operators.yaml).
# inherit: false for a link that explains its effect node only, not the
# effect's refinements: a sensor or controller fault into deviation-detected
# (or a stuck sensor into a discrete check) makes an *apparent* failure, and
# never explains a real collision below it. Links inherit by default.
# The graph may have cycles (a part lost by a collision lies in the cell as an
# unexpected object for the next motion); explanation chains are simple paths.
links:
  # --------------------------------------------- external exceptions -> execution failures
  - cause: unexpected-object
    effect: collision
    weight: 0.6
    description: an object the world model does not know stands or moves in the robot's path and is hit
  # contact-motion: how what the robot touched behaved while the arm was held still after
  # the stop (engine/supervisor/diagnose.py, object_motion): the one reading that tells a
  # moving object from a still one, which the force trace of the move itself cannot.
  - cause: unexpected-moving-object
    effect: collision-in-part
    weight: 0.4
    description: a moving object crosses the path and hits the carried part from the side
    supports: [contact-motion=moving]
    excludes: [contact-motion=still]
  - cause: unexpected-moving-object
    effect: collision-in-tool
    weight: 0.4
    description: a moving object crosses the path and hits the gripper
    supports: [contact-motion=moving]
    excludes: [contact-motion=still]
  - cause: unexpected-moving-object
    effect: front-collision
    weight: 0.2
    description: an object moving across the path meets the robot's leading face
    supports: [contact-motion=moving]
    excludes: [contact-motion=still]
  - cause: unexpected-moving-object
    effect: obstruction
    weight: 0.2
    description: an object pushed into the robot's path keeps pressing against it, so it cannot go on
    supports: [contact-motion=moving]
    excludes: [contact-motion=still]
  - cause: unexpected-stopped-object
    effect: front-collision
    weight: 0.5
    description: the robot runs head-on into an object standing in its path
    supports: [contact-motion=still]
    excludes: [contact-motion=moving]
  - cause: unexpected-stopped-object
    effect: obstruction
    weight: 0.4
    description: an object standing in the path blocks the motion before the goal
    supports: [contact-motion=still]
    excludes: [contact-motion=moving]
  - cause: misplaced-part
    effect: obstruction
    # below unexpected-stopped-object -> obstruction (0.4): with no evidence either way, an
    # object standing in the path is the more common blocker (paper V-B-1: "in most cases an
    # object was placed ... in the robot arm motion path")
    weight: 0.3
    description: a part out of place blocks the approach (the part to place meets another part or the jig)
  - cause: misplaced-part
    effect: front-collision
    weight: 0.3
    description: the carried part runs into a part left out of place at the goal
  - cause: misplaced-part
    effect: part-not-grasped
    weight: 0.4
    description: the gripper closes where the part should be, but it is elsewhere
    supports: [gripper-state=closed]
    excludes: [gripper-state=clamping, gripper-state=open]
  - cause: defective-part
    effect: obstruction
    weight: 0.3
    description: a part out of tolerance jams in the jig or the hole
  - cause: defective-part
    effect: part-slippage
    weight: 0.2
    description: an undersized part is not held firmly and slides in the fingers
  - cause: wrong-tool-attached
    effect: precondition-not-met
    weight: 0.7
    description: the operation needs another tool than the one on the flange (tool-attached tells which)
    excludes: [tool-attached=none]
  - cause: wrong-tool-attached
    effect: collision-in-tool
    weight: 0.2
    description: a larger tool than planned hits the surroundings
  - cause: wrong-tool-attached
    effect: part-not-grasped
    weight: 0.3
    description: the fingers of the wrong tool do not fit the part
    supports: [gripper-state=closed]
    excludes: [gripper-state=clamping, gripper-state=open]
  - cause: tool-missing-in-magazine
    effect: precondition-not-met
    weight: 0.6
    description: the exchange-tool operation finds no tool in the slot it should take it from
  - cause: feeder-empty
    effect: part-missing
    weight: 0.7
    description: the feeder has no stock, so no part is presented at the pick position
    supports: [feeder-stock=false, part-in-feeder=false]
    excludes: [feeder-stock=true, part-in-feeder=true]
  - cause: jig-missing
    effect: misplaced-part
    weight: 0.5
    description: with no jig, the released part does not end where the world model puts it
    supports: [jig-present=false]
    excludes: [jig-present=true]
  - cause: jig-missing
    effect: precondition-not-met
    weight: 0.5
    description: place and mate need the jig at its place
    supports: [jig-present=false]
    excludes: [jig-present=true]
  # ------------------------------------------------ system faults -> execution failures
  - cause: feeder-faulty
    effect: part-missing
    weight: 0.5
    description: the feeder has stock but a fault keeps it from presenting a part
    supports: [feeder-problem=true, part-in-feeder=false]
    excludes: [feeder-problem=false, part-in-feeder=true]
  - cause: gripper-fault
    effect: part-lost
    weight: 0.3
    description: the gripper opens during motion and the part falls (a loose grip that lets it slide is gripper-weak-grip)
    excludes: [gripper-state=clamping, gripper-state=closed]
  - cause: gripper-weak-grip
    effect: part-slippage
    weight: 0.5
    description: too little clamping force lets the part slide under acceleration
  - cause: gripper-does-not-close
    effect: part-not-grasped
    weight: 0.6
    description: the fingers stay open, so the part is not taken
    excludes: [gripper-state=clamping, gripper-state=closed]
  - cause: gripper-does-not-open
    effect: part-not-released
    weight: 0.6
    description: the fingers stay closed on the part after the ungrasp command
    excludes: [gripper-state=open]
  - cause: ft-sensor-fault
    effect: deviation-detected
    weight: 0.2
    inherit: false
    description: a faulty force/torque signal looks like a deviation although the world is nominal
    excludes: [ft-signal=ok]
  - cause: ft-dropout
    effect: deviation-detected
    weight: 0.3
    inherit: false
    description: missing samples break the profile and trip the nominal band
    supports: [ft-signal=dropout]
    excludes: [ft-signal=ok]
  - cause: ft-frozen
    effect: deviation-detected
    weight: 0.3
    inherit: false
    description: a frozen signal leaves the band as soon as the nominal profile changes
    supports: [ft-signal=frozen]
    excludes: [ft-signal=ok]
  - cause: ft-saturated
    effect: deviation-detected
    weight: 0.3
    inherit: false
    description: a saturated signal sits at the range limit, far outside the band
    supports: [ft-signal=saturated]
    excludes: [ft-signal=ok]
  - cause: ft-nan
    effect: deviation-detected
    weight: 0.3
    inherit: false
    description: non-numeric samples cannot be inside any band
    supports: [ft-signal=nan]
    excludes: [ft-signal=ok]
  - cause: controller-late
    effect: deviation-detected
    weight: 0.2
    inherit: false
    description: late increments shift the trace in time against the nominal profile
    supports: [controller=late]
    excludes: [controller=ok]
  - cause: controller-not-answering
    effect: operation-aborted
    weight: 0.6
    description: the motion stops when the controller no longer answers
    supports: [controller=timeout]
    excludes: [controller=ok]
  - cause: connection-lost
    effect: operation-aborted
    weight: 0.6
    description: with the link lost, the operation cannot be driven to its end
    supports: [controller=disconnected]
    excludes: [controller=ok]
  - cause: robot-error-reported
    effect: operation-aborted
    weight: 0.5
    description: the controller stops the robot on an error of its own
  - cause: discrete-sensor-stuck
    effect: intended-effect-not-achieved
    weight: 0.1
    inherit: false
    description: a stuck sensor denies an effect that was in fact achieved
  - cause: discrete-sensor-stuck
    effect: precondition-not-met
    weight: 0.1
    inherit: false
    description: a stuck sensor denies a precondition that in fact holds
  # ----------------------------------------------- execution failures -> execution failures
  - cause: collision-in-part
    effect: part-moved
    weight: 0.6
    description: the impact on the part moves it in the fingers without dropping it
    excludes: [gripper-state=closed, gripper-state=open]
  - cause: collision-in-part
    effect: part-lost
    weight: 0.4
    description: the impact on the part knocks it out of the fingers
    supports: [gripper-state=closed]
    excludes: [gripper-state=clamping]
  - cause: front-collision
    effect: part-moved
    weight: 0.5
    description: the head-on impact pushes the part back in the fingers
    excludes: [gripper-state=closed, gripper-state=open]
  - cause: front-collision
    effect: part-lost
    weight: 0.4
    description: the head-on impact knocks the part out of the fingers
    supports: [gripper-state=closed]
    excludes: [gripper-state=clamping]
  - cause: collision-in-tool
    effect: part-slightly-moved
    weight: 0.3
    description: an impact on the gripper body shakes the part a little in the fingers
    excludes: [gripper-state=closed]
  - cause: obstruction
    effect: part-moved
    weight: 0.3
    description: the blocked part is pushed against the fingers while the robot presses on
    excludes: [gripper-state=closed]
  - cause: part-slippage
    effect: part-lost
    weight: 0.6
    description: a part that slides far enough falls out of the fingers
    supports: [gripper-state=closed]
    excludes: [gripper-state=clamping, gripper-state=open]
  - cause: part-slippage
    effect: part-slightly-moved
    weight: 0.4
    description: a short slide leaves the part held but out of its nominal pose
    excludes: [gripper-state=closed]
  - cause: part-missing
    effect: part-not-grasped
    weight: 0.6
    description: with no part at the pick position the gripper closes on nothing
    supports: [gripper-state=closed, part-in-feeder=false]
    excludes: [gripper-state=clamping, gripper-state=open, part-in-feeder=true]
  - cause: part-moved
    effect: collision
    weight: 0.5
    description: >-
      a part an earlier collision moved in the fingers meets the jig or the base part where it
      is placed (part-position: the world model marks the held part's position unsure after a
      collision that no part strategy put right)
    supports: [part-position=unsure]
  # ------------------------------------------------ execution failures -> external exceptions
  - cause: part-lost
    effect: unexpected-stopped-object
    weight: 0.3
    description: a dropped part lies in the cell, where the next motions may hit it
  - cause: part-lost
    effect: misplaced-part
    weight: 0.3
    description: a dropped part is no longer where the world model puts it
