mechanism: chain_8
summary: Planar 8-link serial chain with relative joint angles (generation benchmark)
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
  l4: 0.2
  lg4: 0.1
  m4: 1.0
  J4: 0.004
  l5: 0.2
  lg5: 0.1
  m5: 1.0
  J5: 0.004
  l6: 0.2
  lg6: 0.1
  m6: 1.0
  J6: 0.004
  l7: 0.2
  lg7: 0.1
  m7: 1.0
  J7: 0.004
  l8: 0.2
  lg8: 0.1
  m8: 1.0
  J8: 0.004
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [q1, q2, q3, q4, q5, q6, q7, q8]
    frames:
      B1: {parent: ground, angle: q1, origin: [0, 0]}
      B2: {parent: B1, angle: q2, origin: [l1, 0]}
      B3: {parent: B2, angle: q3, origin: [l2, 0]}
      B4: {parent: B3, angle: q4, origin: [l3, 0]}
      B5: {parent: B4, angle: q5, origin: [l4, 0]}
      B6: {parent: B5, angle: q6, origin: [l5, 0]}
      B7: {parent: B6, angle: q7, origin: [l6, 0]}
      B8: {parent: B7, angle: q8, origin: [l7, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: J1}
      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: J2}
      link3: {frame: B3, mass: m3, com: [lg3, 0], inertia: J3}
      link4: {frame: B4, mass: m4, com: [lg4, 0], inertia: J4}
      link5: {frame: B5, mass: m5, com: [lg5, 0], inertia: J5}
      link6: {frame: B6, mass: m6, com: [lg6, 0], inertia: J6}
      link7: {frame: B7, mass: m7, com: [lg7, 0], inertia: J7}
      link8: {frame: B8, mass: m8, com: [lg8, 0], inertia: J8}
    points:
      tip: {frame: B8, at: [l8, 0]}
actuators: {tau1: q1, tau2: q2, tau3: q3, tau4: q4, tau5: q5, tau6: q6, tau7: q7, tau8: q8}
