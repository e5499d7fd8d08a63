# expect: 3:14: error: 'mg_l' is reserved: names starting with 'mg_' belong to mechgen
mechanism: rr
parameters: {mg_l: 1}
subsystems:
  arm:
    coordinates: [th1]
