# expect: 4:7: error: the default of parameter 'l1' is not a finite real number
mechanism: rr
parameters:
  l1: sqrt(-1)
subsystems:
  arm:
    coordinates: [th1]
