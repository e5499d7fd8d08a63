# expect: 13:38: error: unknown key 'angel' in the orientation of body 'link1' (did you mean 'angle'?)
mechanism: arm
dimensions: 3
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, J: 0.006, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0, 0], inertia: {xx: J, yy: J, zz: J},
              orientation: {axis: x, angel: 0.3}}
