# expect: 6:3: error: duplicate parameter 'l1' (first at 4:3)
mechanism: rr
parameters:
  l1: 0.25
  m1: 1
  l1: 0.3
subsystems:
  arm:
    coordinates: [th1]
