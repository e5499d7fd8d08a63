# expect: 12:41: error: the com of body 'link1' has 3 components, but the description is planar; write 'dimensions: 3' at the top for a spatial mechanism
mechanism: rr
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, Jz1: 0.006, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0, 0], inertia: Jz1}
