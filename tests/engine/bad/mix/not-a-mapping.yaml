# expect: CP101 2
- nominal: 0.5
