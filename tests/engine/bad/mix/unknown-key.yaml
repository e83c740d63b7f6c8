# expect: CP102 3
nominal: 0.1
rate: 3
