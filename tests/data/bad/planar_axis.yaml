# expect: 9:40: error: frame 'B1' has an axis, but the description is planar (every frame rotates about z); write 'dimensions: 3' at the top for a spatial mechanism
mechanism: rr
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, Jz1: 0.006, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1, axis: [0, 0, 1]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
