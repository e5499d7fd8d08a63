# expect: 10:34: error: the axis of frame 'B1' must be x, y, z or a vector, got 'w'
mechanism: arm
dimensions: 3
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, J: 0.006, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, axis: w, angle: th1}
