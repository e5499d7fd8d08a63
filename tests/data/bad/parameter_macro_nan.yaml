# expect: 4:3: error: 'NAN' is a macro of <cmath> and cannot name a parameter
mechanism: rr
parameters:
  NAN: 1.0
subsystems:
  arm:
    coordinates: [th1]
