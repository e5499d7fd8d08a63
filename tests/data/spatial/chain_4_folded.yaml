# The first four links of mechanisms/bench/spatial_chain_6.yaml (axes z, y, y, x, full tensors),
# generated with --fold-parameters by the determinism test: with its lengths such as
# 0.21000000000000002 the folded sums came out in either sign, and so the kernels differed from
# run to run, three outputs in four runs, before the nesting fixed one sign per sum.
mechanism: spatial_chain_4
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
    coordinates: [q1, q2, q3, q4]
    frames:
      F1: {parent: ground, origin: [0, 0, 0], axis: z, angle: q1}
      F2: {parent: F1, origin: [l1, 0, 0], axis: y, angle: q2}
      F3: {parent: F2, origin: [l2, 0, 0], axis: y, angle: q3}
      F4: {parent: F3, origin: [l3, 0, 0], axis: x, angle: q4}
    bodies:
      b1: {frame: F1, mass: m1, com: [l1/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b2: {frame: F2, mass: m2, com: [l2/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b3: {frame: F3, mass: m3, com: [l3/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
      b4: {frame: F4, mass: m4, com: [l4/2, 0.01, 0.02], inertia: {xx: 0.002, yy: 0.01, zz: 0.011, xy: 0.0003, xz: 0.0002, yz: -0.0001}}
actuators: {t1: q1, t2: q2, t3: q3, t4: q4}
