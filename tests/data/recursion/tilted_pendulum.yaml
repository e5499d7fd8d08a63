# A pendulum about an axis given in parameters, [cos(c), 0, sin(c)], on a yaw joint (recursion test).
mechanism: tilted_pendulum
dimensions: 3
parameters: {m: 1.0, l: 0.4, c: 0.3, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      A: {parent: ground, axis: z, angle: th1}
      B: {parent: A, origin: [0.1, 0, 0], axis: ["cos(c)", 0, "sin(c)"], angle: th2}
    bodies:
      bob: {frame: B, mass: m, com: [0, l, 0], inertia: {xx: 0.01, yy: 0.002, zz: 0.01}}
actuators: {t1: th1, t2: th2}
