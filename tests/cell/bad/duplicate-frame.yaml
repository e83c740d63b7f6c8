# expect: CM104 5
servers: []
frames:
  robot: {doc: one}
  robot: {doc: two}
