# expect: CM100 5
servers: [operational_server]
frames:
  robot:
    doc: "an arm
