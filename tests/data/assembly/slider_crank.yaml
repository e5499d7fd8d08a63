mechanism: slider_crank_test
summary: Slider-crank (crank r, rod l > r, slider on the x axis), absolute rod angle; test data for the assembly modes (tests/assembly_mode_test.cpp)
parameters:
  r: 0.1             # crank, pivot at the origin
  l: 0.3             # connecting rod
  m: 1.0
  J: 0.01
  g: 9.81
gravity: [0, -g]
subsystems:
  crank:
    coordinates: [th1, ph]         # th1 the crank's angle, ph the rod's (both from the x axis)
    frames:
      C: {parent: ground, angle: th1}
      K: {parent: ground, origin: ["r*cos(th1)", "r*sin(th1)"], angle: ph}
    bodies:
      crank: {frame: C, mass: m, com: [r/2, 0], inertia: J}
      rod: {frame: K, mass: m, com: [l/2, 0], inertia: J}
    points:
      P: {frame: K, at: [l, 0]}
  slider:
    coordinates: [s]
    frames:
      S: {parent: ground, offset: s}
    bodies:
      block: {frame: S, mass: m, inertia: J}
    points:
      P: {frame: S}
couplings:
  - [crank.P, slider.P]
actuators: {tau: th1}
independent: [th1]
assembly:            # the slider ahead of the crank's pivot (s > 0)
  th1: 0
  ph: 0
  s: 0.4
