# expect: OP100 -
answers:
  - classification: ["café"]
