# expect: 14:5: error: a distance is missing the key 'length'
mechanism: arm
dimensions: 3
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, J: 0.006, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
    points:
      elbow: {frame: B1, at: [l1, 0, 0]}
distances:
  - {between: [arm.elbow, ground.O]}
