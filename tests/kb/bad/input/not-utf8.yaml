# expect: KB100 -
nodes:
  collision: {description: "café"}
