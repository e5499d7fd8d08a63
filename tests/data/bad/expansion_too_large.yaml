# expect: 13:43: error: expression expands to more than 100 terms, the limit for one expression (a sum of n terms to the power k has C(n+k-1, k))
mechanism: rr
parameters: {l1: 0.25, lg1: 0.1, lg2: 0.12, l2: 0.25, m1: 1.0, m2: 0.8, Jz1: 0.006, Jz2: 0.005, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m2, com: ["(lg1+l1+l2+lg2)^1000", 0], inertia: Jz2}
