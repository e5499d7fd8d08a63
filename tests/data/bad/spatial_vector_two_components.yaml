# expect: 10:36: error: the origin of frame 'B1' must have 3 components [x, y, z], got 2
mechanism: arm
dimensions: 3
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, J: 0.006, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, origin: [0, l1], axis: z, angle: th1}
