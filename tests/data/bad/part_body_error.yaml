# expect: 10:31: error: the mass of point mass 'block' must be positive, got '0'
mechanism: m
parameters: {l1: 0.25, m1: 1}
parts:
  slider:
    coordinates: [s]
    frames:
      S: {parent: ground, offset: s}
    masses:
      block: {frame: S, mass: 0, at: [s, 0]}
subsystems:
  rail:
    part: slider
