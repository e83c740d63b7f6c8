# expect: CP100 3
nominal: 0.5
provoke: slippage: transfer
