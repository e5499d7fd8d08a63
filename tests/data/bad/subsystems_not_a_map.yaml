# expect: 4:3: error: subsystems must be a map, got a sequence
mechanism: rr
subsystems:
  - arm
