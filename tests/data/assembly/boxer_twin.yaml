mechanism: boxer_twin_test
summary: Opposed twin slider-crank (one crank with pins on either side of its pivot, two rods as long as the crank's arms, two sliders on the x axis either side); test data for the assembly modes (tests/loop_modes_test.cpp)
parameters:
  r: 0.1             # the crank's arms: pins at r either side of the pivot
  l: 0.1             # the rods (= r: each loop's two branches cross when the crank stands upright)
  m: 1.0
  J: 0.01
  g: 9.81
gravity: [0, -g]
subsystems:
  crank:
    coordinates: [th1, pha, phb]   # the crank's angle, the rods' (all from the x axis)
    frames:
      C: {parent: ground, angle: th1}
      Ka: {parent: ground, origin: ["r*cos(th1)", "r*sin(th1)"], angle: pha}
      Kb: {parent: ground, origin: ["-r*cos(th1)", "-r*sin(th1)"], angle: phb}
    bodies:
      crank: {frame: C, mass: m, com: [0, 0], inertia: J}
      rod_a: {frame: Ka, mass: m, com: [l/2, 0], inertia: J}
      rod_b: {frame: Kb, mass: m, com: [l/2, 0], inertia: J}
    points:
      Pa: {frame: Ka, at: [l, 0]}
      Pb: {frame: Kb, at: [l, 0]}
  slider_a:
    coordinates: [sa]
    frames:
      Sa: {parent: ground, offset: sa}
    bodies:
      block: {frame: Sa, mass: m, inertia: J}
    points:
      P: {frame: Sa}
  slider_b:
    coordinates: [sb]
    frames:
      Sb: {parent: ground, offset: sb}
    bodies:
      block: {frame: Sb, mass: m, inertia: J}
    points:
      P: {frame: Sb}
couplings:
  - [crank.Pa, slider_a.P]
  - [crank.Pb, slider_b.P]
actuators: {tau: th1}
independent: [th1]
assembly:            # slider a ahead of the pivot (sa > 0), slider b behind it (sb < 0)
  th1: 0
  pha: 0
  phb: 3.141592653589793
  sa: 0.2
  sb: -0.2
