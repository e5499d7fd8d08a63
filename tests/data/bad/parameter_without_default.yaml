# expect: 4:3: error: the default of parameter 'l1' has no value
mechanism: rr
parameters:
  l1:
subsystems:
  arm:
    coordinates: [th1]
