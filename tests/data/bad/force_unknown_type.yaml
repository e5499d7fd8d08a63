# expect: 16:17: error: unknown force type 'sprung' in force 's' (did you mean 'spring'?)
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
      s: {type: sprung, between: [A, P], k: k}
