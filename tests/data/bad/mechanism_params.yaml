# expect: 2:12: error: 'Params' is a name of the emitted code (struct Params in the mechanism's namespace) and cannot name a mechanism
mechanism: Params
subsystems:
  arm:
    coordinates: [th1]
