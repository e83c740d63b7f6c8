# expect: PL101 1
