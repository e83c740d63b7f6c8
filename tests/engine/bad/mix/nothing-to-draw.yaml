# expect: CP101 1
nominal: 0.5
