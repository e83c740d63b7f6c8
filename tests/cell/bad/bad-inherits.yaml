# expect: CM114 7
servers: []
frames:
  relation: {doc: root, type: intransitive}
  plays:
    is_a: relation
    inherits: everything
