# expect: CP103 2
provoke: slippage
