# expect: 4:7: error: expression is not real: it holds the imaginary number 'I' (a square root or a logarithm of a negative number)
mechanism: rr
parameters:
  l1: sqrt(-1)
subsystems:
  arm:
    coordinates: [th1]
