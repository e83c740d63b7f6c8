# expect: CP111 5
provoke:
  - kind: slippage
    nodes:
      - nowhere
