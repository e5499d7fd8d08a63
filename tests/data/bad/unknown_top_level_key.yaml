# expect: 3:1: error: unknown key 'subsytems' in the description (did you mean 'subsystems'?)
mechanism: rr
subsytems:
  arm:
    coordinates: [th1]
