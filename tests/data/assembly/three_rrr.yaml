mechanism: three_rrr_test
summary: Planar 3-RRR parallel manipulator (three RR legs from a fixed triangle to a moving one), absolute link angles, platform coordinates x, y, phi; test data for the assembly modes (tests/loop_modes_test.cpp)
parameters:
  Rb: 0.5            # base joints on a circle of radius Rb, at 90, 210 and 330 degrees
  rp: 0.1            # platform joints on a circle of radius rp about the platform's centre
  l1: 0.3            # proximal links
  l2: 0.3            # distal links
  m: 0.5
  J: 0.004
  mp: 1.0
  Jp: 0.01
  g: 9.81
gravity: [0, -g]
subsystems:
  platform:
    coordinates: [x, y, phi]
    frames:
      P: {parent: ground, origin: [x, y], angle: phi}
    bodies:
      plate: {frame: P, mass: mp, inertia: Jp}
    points:
      C1: {frame: P, at: ["rp*cos(pi/2)", "rp*sin(pi/2)"]}
      C2: {frame: P, at: ["rp*cos(pi/2 + 2*pi/3)", "rp*sin(pi/2 + 2*pi/3)"]}
      C3: {frame: P, at: ["rp*cos(pi/2 + 4*pi/3)", "rp*sin(pi/2 + 4*pi/3)"]}
  leg1:
    coordinates: [t11, t12]        # the proximal and the distal link's angle, from the x axis
    frames:
      A: {parent: ground, origin: ["Rb*cos(pi/2)", "Rb*sin(pi/2)"], angle: t11}
      D: {parent: ground, origin: ["Rb*cos(pi/2) + l1*cos(t11)", "Rb*sin(pi/2) + l1*sin(t11)"], angle: t12}
    bodies:
      proximal: {frame: A, mass: m, com: [l1/2, 0], inertia: J}
      distal: {frame: D, mass: m, com: [l2/2, 0], inertia: J}
    points:
      tip: {frame: D, at: [l2, 0]}
  leg2:
    coordinates: [t21, t22]
    frames:
      A: {parent: ground, origin: ["Rb*cos(pi/2 + 2*pi/3)", "Rb*sin(pi/2 + 2*pi/3)"], angle: t21}
      D: {parent: ground, origin: ["Rb*cos(pi/2 + 2*pi/3) + l1*cos(t21)", "Rb*sin(pi/2 + 2*pi/3) + l1*sin(t21)"], angle: t22}
    bodies:
      proximal: {frame: A, mass: m, com: [l1/2, 0], inertia: J}
      distal: {frame: D, mass: m, com: [l2/2, 0], inertia: J}
    points:
      tip: {frame: D, at: [l2, 0]}
  leg3:
    coordinates: [t31, t32]
    frames:
      A: {parent: ground, origin: ["Rb*cos(pi/2 + 4*pi/3)", "Rb*sin(pi/2 + 4*pi/3)"], angle: t31}
      D: {parent: ground, origin: ["Rb*cos(pi/2 + 4*pi/3) + l1*cos(t31)", "Rb*sin(pi/2 + 4*pi/3) + l1*sin(t31)"], angle: t32}
    bodies:
      proximal: {frame: A, mass: m, com: [l1/2, 0], inertia: J}
      distal: {frame: D, mass: m, com: [l2/2, 0], inertia: J}
    points:
      tip: {frame: D, at: [l2, 0]}
couplings:
  - [leg1.tip, platform.C1]
  - [leg2.tip, platform.C2]
  - [leg3.tip, platform.C3]
actuators: {tau1: t11, tau2: t21, tau3: t31}
independent: [x, y, phi]
assembly:            # the platform centred; every elbow on the left of its base -> platform joint line
  x: 0
  y: 0
  phi: 0
  t11: -0.73
  t12: -2.41
  t21: 1.36
  t22: -0.32
  t31: -2.82
  t32: 1.78
