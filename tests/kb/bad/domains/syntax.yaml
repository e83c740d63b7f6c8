name: syntax
attributes:
  behavior: [normal, failure
top_level: [behavior]
