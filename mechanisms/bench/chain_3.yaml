mechanism: chain_3
summary: Planar 3-link serial chain with relative joint angles (generation benchmark)
parameters:
  l1: 0.2
  lg1: 0.1
  m1: 1.0
  J1: 0.004
  l2: 0.2
  lg2: 0.1
  m2: 1.0
  J2: 0.004
  l3: 0.2
  lg3: 0.1
  m3: 1.0
  J3: 0.004
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [q1, q2, q3]
    frames:
      B1: {parent: ground, angle: q1, origin: [0, 0]}
      B2: {parent: B1, angle: q2, origin: [l1, 0]}
      B3: {parent: B2, angle: q3, origin: [l2, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: J1}
      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: J2}
      link3: {frame: B3, mass: m3, com: [lg3, 0], inertia: J3}
    points:
      tip: {frame: B3, at: [l3, 0]}
actuators: {tau1: q1, tau2: q2, tau3: q3}
