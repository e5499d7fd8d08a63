# expect: 8:19: error: coordinate 'th1' has the same name as the parameter at 5:3
mechanism: rr
parameters:
  l1: 0.25
  th1: 1
subsystems:
  arm:
    coordinates: [th1]
