# expect: 10:32: error: expression has a product of numbers too large to compute exactly (more than 1000000 bits)
mechanism: rr
parameters: {l1: 0.25, m1: 1.0, Jz1: 0.006, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: "th2 * (2^999)^999 / (2^999)^999", origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [l1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m1, com: [l1, 0], inertia: Jz1}
