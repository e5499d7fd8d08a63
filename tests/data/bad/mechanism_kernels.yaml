# expect: 2:12: error: 'Kernels' is a name of the emitted code (struct Kernels in the mechanism's namespace) and cannot name a mechanism
mechanism: Kernels
subsystems:
  arm:
    coordinates: [th1]
