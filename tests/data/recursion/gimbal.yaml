# An asymmetric rigid body in a three-axis gimbal (yaw about z, then x, then y), its centre of
# mass at the axes' common point: it only turns (work-free terms test: omega x I omega by hand).
mechanism: gimbal
dimensions: 3
parameters: {m: 1.5, g: 9.81}
gravity: [0, 0, -g]
subsystems:
  gimbal:
    coordinates: [q1, q2, q3]
    frames:
      yaw: {parent: ground, axis: z, angle: q1}
      pitch: {parent: yaw, axis: x, angle: q2}
      roll: {parent: pitch, axis: y, angle: q3}
    bodies:
      rotor: {frame: roll, mass: m, inertia: {xx: 0.02, yy: 0.05, zz: 0.08, xy: 0.004, xz: -0.003, yz: 0.006}}
actuators: {t1: q1, t2: q2, t3: q3}
