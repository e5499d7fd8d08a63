# expect: 10:436: error: expression nests parentheses deeper than 100 levels
mechanism: deep
parameters: {m1: 1.0, l1: 0.5}
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, angle: th1, origin: [0, 0]}
    bodies:
      link1: {frame: B1, mass: "sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(sin(m1)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))", com: [l1, 0], inertia: 0.01}
actuators: {tau1: th1}
