# expect: 3:14: error: 'sin' is reserved in expressions and cannot name a parameter
mechanism: rr
parameters: {sin: 1}
subsystems:
  arm:
    coordinates: [th1]
