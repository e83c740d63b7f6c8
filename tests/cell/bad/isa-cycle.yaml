# expect: CM111 4
servers: [operational_server]
frames:
  a: {is_a: b}
  b: {is_a: a}
