# expect: KB100 3
nodes:
  collision: {level: 2, description: "a bell  in the text"}
