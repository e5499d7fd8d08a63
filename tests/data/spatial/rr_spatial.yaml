# rr.yaml written as a spatial description: every rotation about z, every vector with z = 0, each
# link's tensor with its moment about z from rr.yaml and moments about x and y that planar motion
# never excites. spatial_derivation_test checks it gives rr.yaml's model exactly.
mechanism: rr_spatial
dimensions: 3
parameters: {l1: 0.25, lg1: 0.10, lg2: 0.12, m1: 1.0, m2: 0.8, Jz1: 0.006, Jz2: 0.005, Jx: 0.001, g: 9.81}
gravity: [0, -g, 0]
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
      B2: {parent: B1, axis: [0, 0, 1], angle: th2, origin: [l1, 0, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0, 0], inertia: {xx: Jx, yy: Jz1, zz: Jz1}}
      link2: {frame: B2, mass: m2, com: [lg2, 0, 0], inertia: {xx: Jx, yy: Jz2, zz: Jz2}}
actuators: {tau1: th1, tau2: th2}
