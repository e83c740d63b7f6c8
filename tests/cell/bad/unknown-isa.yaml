# expect: CM110 5
servers: [operational_server]
frames:
  scara:
    is_a: robt
