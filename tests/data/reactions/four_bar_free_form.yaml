mechanism: four_bar_free_form_test
summary: The Grashof four-bar of tests/data/assembly/four_bar.yaml with its loop closed by two free-form constraint rows instead of a coupling; test data for the constraint forces (tests/reactions_test.cpp)
parameters:
  a: 0.1             # crank, pivot at the origin
  b: 0.35            # coupler
  c: 0.3             # rocker, pivot at (d, 0)
  d: 0.4             # ground link
  m1: 1.0            # masses, each centre of mass at mid-link
  m2: 1.0
  m3: 1.0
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
      crank: {frame: C, mass: m1, com: [a/2, 0], inertia: J}
      coupler: {frame: K, mass: m2, com: [b/2, 0], inertia: J}
  rocker:
    coordinates: [th3]
    frames:
      R: {parent: ground, origin: [d, 0], angle: th3}
    bodies:
      rocker: {frame: R, mass: m3, com: [c/2, 0], inertia: J}
constraints:         # the pin: the coupler's far end minus the rocker's, x then y
  - a*cos(th1) + b*cos(th2) - d - c*cos(th3)
  - a*sin(th1) + b*sin(th2) - c*sin(th3)
actuators: {tau: th1}
independent: [th1]
assembly:            # the pin above the line crank pin - rocker pivot, as in four_bar.yaml
  th1: 0
  th2: 0.95
  th3: 1.9
