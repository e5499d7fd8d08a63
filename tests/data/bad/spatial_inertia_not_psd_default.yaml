# expect: 12:63: error: the inertia of body 'link1' is not positive semidefinite at the parameters' defaults
mechanism: arm
dimensions: 3
parameters: {lg1: 0.1, m1: 1.0, J: 0.006, Jxy: 0.01, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0, 0], inertia: {xx: J, yy: J, zz: J, xy: Jxy}}
