# expect: 13:41: error: balance names unknown subsystem 'leg'
mechanism: arm
dimensions: 3
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, J: 0.006, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
    masses:
      c: {frame: B1, mass: m1, at: [lg1, 0, 0]}
balance: {unknowns: [lg1], subsystems: [leg]}
