# expect: CM116 5
servers: [operational_server]
frames:
  robot:
    speed: {value: 1.0, colour: red}
