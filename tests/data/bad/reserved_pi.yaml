# expect: 5:19: error: 'pi' is reserved in expressions and cannot name a coordinate
mechanism: rr
subsystems:
  arm:
    coordinates: [pi]
