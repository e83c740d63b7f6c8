# expect: CP103 3
faults:
  - ft-dropout
