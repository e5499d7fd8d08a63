# expect: 10:45: error: expression is not real: it holds the imaginary number 'I' (a square root or a logarithm of a negative number)
mechanism: rr
parameters: {l1: 0.25, m1: 1.0, Jz1: 0.006, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1 + sqrt(-1), 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [l1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m1, com: [l1, 0], inertia: Jz1}
