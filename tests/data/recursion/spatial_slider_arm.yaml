mechanism: spatial_slider_arm
summary: >-
  A carriage on a slanted spatial rail carrying a two-axis arm: a frame about a slanted axis
  whose angle is offset by a parameter, tilted tensors and a point mass (recursion test)
dimensions: 3
parameters: {m1: 1.2, m2: 0.7, m3: 0.4, mt: 0.2, l: 0.3, a: 0.4, b: 0.25, g: 9.81}
gravity: [0, -2, -g]
subsystems:
  carriage:
    coordinates: [s, th1, th2]
    frames:
      S: {parent: ground, offset: s, direction: [0.48, 0.6, 0.64]}
      A: {parent: S, origin: [0.1, 0, 0.05], axis: [0, 0.6, 0.8], angle: th1 + a}
      B: {parent: A, origin: [l, 0.02, 0], axis: x, angle: th2}
    bodies:
      carriage: {frame: S, mass: m1, com: [0, 0.01, 0], inertia: {xx: 0.02, yy: 0.03, zz: 0.025, xy: 0.001}}
      upper: {frame: A, mass: m2, com: [l/2, 0.01, -0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xz: 0.0005, yz: -0.0003}}
      lower:
        frame: B
        mass: m3
        com: [0.05, 0.1, 0.02]
        inertia: {xx: 0.004, yy: 0.001, zz: 0.0045, xy: 0.0002, xz: -0.0001, yz: 0.0003}
        orientation: {axis: [1, 1, 1], angle: b}
    masses:
      tip: {frame: B, mass: mt, at: [0, 0.2, 0]}
actuators: {f: s, tau1: th1, tau2: th2}
