mechanism: four_bar_test
summary: Grashof crank-rocker four-bar (crank 0.1 shortest, 0.1 + 0.4 < 0.35 + 0.3), absolute angles; test data for the assembly modes (tests/assembly_mode_test.cpp)
parameters:
  a: 0.1             # crank, pivot at the origin
  b: 0.35            # coupler
  c: 0.3             # rocker, pivot at (d, 0)
  d: 0.4             # ground link
  m: 1.0
  J: 0.01
  g: 9.81
gravity: [0, -g]
subsystems:
  crank:
    coordinates: [th1, th2]        # th1 the crank's angle, th2 the coupler's (both from the x axis)
    frames:
      C: {parent: ground, angle: th1}
      K: {parent: ground, origin: ["a*cos(th1)", "a*sin(th1)"], angle: th2}
    bodies:
      crank: {frame: C, mass: m, com: [a/2, 0], inertia: J}
      coupler: {frame: K, mass: m, com: [b/2, 0], inertia: J}
    points:
      B: {frame: K, at: [b, 0]}
  rocker:
    coordinates: [th3]
    frames:
      R: {parent: ground, origin: [d, 0], angle: th3}
    bodies:
      rocker: {frame: R, mass: m, com: [c/2, 0], inertia: J}
    points:
      B: {frame: R, at: [c, 0]}
couplings:
  - [crank.B, rocker.B]
actuators: {tau: th1}
independent: [th1]
assembly:            # the coupler's joint with the rocker above the line crank pin - rocker pivot
  th1: 0
  th2: 0.95
  th3: 1.9
