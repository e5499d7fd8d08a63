# pendulum_serial.yaml with its tip mass as a subsystem of its own (coordinates x, y, z) held at
# the pendulum's tip by a spatial coupling (three equations): the same mechanism.
mechanism: pendulum_coupled
dimensions: 3
parameters: {l: 0.4, h: 0.1, m1: 1.2, c: 0.15, Ixx: 0.002, Iyy: 0.011, Izz: 0.010, Ixy: 0.0004, mt: 0.3, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      yaw: {parent: ground, axis: z, angle: th1}
      pitch: {parent: yaw, origin: [0, 0, h], axis: y, angle: th2}
    bodies:
      rod: {frame: pitch, mass: m1, com: [c, 0, 0], inertia: {xx: Ixx, yy: Iyy, zz: Izz, xy: Ixy}}
    points:
      tip: {frame: pitch, at: [l, 0, 0]}
  load:
    coordinates: [x, y, z]
    frames:
      P: {parent: ground, origin: [x, y, z]}
    masses:
      tip_mass: {frame: P, mass: mt}
    points:
      P: {frame: P}
couplings:
  - [load.P, arm.tip]
actuators: {tau1: th1, tau2: th2}
independent: [th1, th2]
assembly:            # the tip at th1 = th2 = 0
  x: l
  y: 0
  z: h
