# expect: CM101 3
servers: []
frames: [robot, gripper]
