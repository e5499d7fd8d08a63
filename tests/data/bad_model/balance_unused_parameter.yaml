# expect: 13:11: error: cannot balance for 'X': neither the potential energy nor the constraints depend on it
mechanism: unused_unknown
parameters: {l1: 0.25, lg1: 0.1, m1: 1, Jz1: 0.006, g: 9.81, X: 0.5}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, angle: th1}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
actuators: {tau1: th1}
balance: [X]
