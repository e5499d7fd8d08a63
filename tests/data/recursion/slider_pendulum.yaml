mechanism: slider_pendulum
summary: A cart on an inclined rail with a pendulum whose angle is offset by a parameter (recursion test)
parameters: {m1: 1.2, m2: 0.7, mt: 0.2, J2: 0.01, l: 0.3, g: 9.81, a: 0.4}
gravity: [0, -g]
subsystems:
  cart:
    coordinates: [s, th]
    frames:
      S: {parent: ground, offset: s, direction: [0.8, 0.6]}
      P: {parent: S, angle: th + a, origin: [0.1, 0]}
    bodies:
      cart: {frame: S, mass: m1, com: [0, 0], inertia: 0.02}
      bob: {frame: P, mass: m2, com: [l, 0.05], inertia: J2}
    masses:
      tip: {frame: P, mass: mt, at: [2*l, 0]}
actuators: {f: s, tau: th}
