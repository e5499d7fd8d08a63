mechanism: chain_2
summary: Planar 2-link serial chain with relative joint angles (generation benchmark)
parameters:
  l1: 0.2
  lg1: 0.1
  m1: 1.0
  J1: 0.004
  l2: 0.2
  lg2: 0.1
  m2: 1.0
  J2: 0.004
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [q1, q2]
    frames:
      B1: {parent: ground, angle: q1, origin: [0, 0]}
      B2: {parent: B1, angle: q2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: J1}
      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: J2}
    points:
      tip: {frame: B2, at: [l2, 0]}
actuators: {tau1: q1, tau2: q2}
