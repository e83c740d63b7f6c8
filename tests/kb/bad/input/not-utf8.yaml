# expect: KB100 3
nodes:
  collision: {description: "café"}
