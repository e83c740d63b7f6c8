# expect: KB222 7
links:
  - cause: unexpected-object
    effect: collision
    weight: 0.6
    description: an object in the way
    supports: [gripper-state=melted]
