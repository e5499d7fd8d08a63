# A yaw joint carrying a pendulum about an axis given in parameters, [cos(c), 0, sin(c)], whose
# angle is offset by a parameter (th2 + a), with the bob's tensor turned by a third (b about z):
# three parameter angles compounding with the coordinates' (recursion test). Kept small for the
# sanitized suite; with a full tensor turned about [1, 1, 1] and an offset com the same case
# took 28 s to derive before products were linearized factor by factor, 7 s after.
mechanism: compound_angles
dimensions: 3
parameters: {m: 1.0, l: 0.4, a: 0.4, b: 0.25, c: 0.3, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      A: {parent: ground, axis: z, angle: th1}
      B: {parent: A, origin: [0.1, 0, 0], axis: ["cos(c)", 0, "sin(c)"], angle: th2 + a}
    bodies:
      bob:
        frame: B
        mass: m
        com: [0, l, 0]
        inertia: {xx: 0.01, yy: 0.002, zz: 0.011}
        orientation: {axis: z, angle: b}
actuators: {t1: th1, t2: th2}
