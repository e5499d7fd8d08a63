# expect: 2:1: error: the description is missing the key 'mechanism'
summary: no name
subsystems:
  arm:
    coordinates: [th1]
