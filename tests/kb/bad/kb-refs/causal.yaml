links:
  - cause: unexpected-object
    effect: collision
    weight: 0.6
    description: fine
  - cause: unexpected-objekt
    effect: colision
    weight: 0.5
    description: two unknown endpoints
  - cause: gripper-fault
    effect: part-lost
    weight: 1.5
    description: weight out of range
    supports: [gripper-state=half-open, gripper-sensor=open, gripper-state]
    excludes: [gripper-state=open]
  - cause: unexpected-object
    effect: collision
    weight: 0.2
    description: duplicate
  - cause: collision
    effect: collision
    weight: 0.1
    description: self
    supports: [gripper-state=closed]
    excludes: [gripper-state=closed]
