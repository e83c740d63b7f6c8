# expect: KB101 3
nodes:
  - system-fault
  - collision
