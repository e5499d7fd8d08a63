# expect: 6:11: error: invalid YAML: end of sequence flow not found
mechanism: rr
subsystems:
  arm:
    coordinates: [th1, th2
    frames: {}
