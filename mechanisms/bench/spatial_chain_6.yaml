# A six-link spatial chain (axes z, y, y, x, y, x, every link with a full tensor), for timing the
# expanded derivation of long spatial chains (docs/format.md: Spatial mechanisms). Written by hand.
mechanism: spatial_chain_6
dimensions: 3
parameters:
  m1: 1.1
  l1: 0.21000000000000002
  m2: 1.2
  l2: 0.22
  m3: 1.3
  l3: 0.23
  m4: 1.4
  l4: 0.24000000000000002
  m5: 1.5
  l5: 0.25
  m6: 1.6
  l6: 0.26
  g: 9.81
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [q1, q2, q3, q4, q5, q6]
    frames:
      F1: {parent: ground, origin: [0, 0, 0], axis: z, angle: q1}
      F2: {parent: F1, origin: [l1, 0, 0], axis: y, angle: q2}
      F3: {parent: F2, origin: [l2, 0, 0], axis: y, angle: q3}
      F4: {parent: F3, origin: [l3, 0, 0], axis: x, angle: q4}
      F5: {parent: F4, origin: [l4, 0, 0], axis: y, angle: q5}
      F6: {parent: F5, origin: [l5, 0, 0], axis: x, angle: q6}
    bodies:
      b1: {frame: F1, mass: m1, com: [l1/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b2: {frame: F2, mass: m2, com: [l2/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b3: {frame: F3, mass: m3, com: [l3/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b4: {frame: F4, mass: m4, com: [l4/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b5: {frame: F5, mass: m5, com: [l5/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b6: {frame: F6, mass: m6, com: [l6/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
actuators: {t1: q1, t2: q2, t3: q3, t4: q4, t5: q5, t6: q6}
