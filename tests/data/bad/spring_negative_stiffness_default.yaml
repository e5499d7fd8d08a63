# expect: 16:45: error: the stiffness k of spring 's' must not be negative, but is -2 at the parameters' defaults
mechanism: arm
parameters: {m: 1.5, l: 0.2, J: 0.02, a: 0.1, b: 0.15, k: 150, kn: -2, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th]
    frames:
      B: {parent: ground, angle: th}
    bodies:
      link: {frame: B, mass: m, com: [l, 0], inertia: J}
    points:
      A: {frame: ground, at: [0, a]}
      P: {frame: B, at: [b, 0]}
    forces:
      s: {type: spring, between: [A, P], k: kn}
