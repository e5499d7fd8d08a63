# expect: 4:3: error: 'M_PI' is a macro of <cmath> and cannot name a parameter
mechanism: rr
parameters:
  M_PI: 3.14
subsystems:
  arm:
    coordinates: [th1]
