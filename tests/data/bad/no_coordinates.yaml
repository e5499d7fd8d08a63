# expect: 5:5: error: subsystem 'arm' has no coordinates
mechanism: rr
subsystems:
  arm:
    coordinates: []
