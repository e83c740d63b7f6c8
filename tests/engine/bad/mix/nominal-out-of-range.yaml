# expect: CP103 2
nominal: 2
