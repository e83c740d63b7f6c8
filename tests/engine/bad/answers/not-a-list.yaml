# expect: OP101 2
answers: {classification: [execution-failure]}
