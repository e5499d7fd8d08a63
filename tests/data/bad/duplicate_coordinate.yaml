# expect: 5:29: error: duplicate coordinate 'th1' (first at 5:19)
mechanism: rr
subsystems:
  arm:
    coordinates: [th1, th2, th1]
