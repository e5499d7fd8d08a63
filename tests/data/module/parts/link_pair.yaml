# Two links of length l, the second hinged to the end of the first (angle a2 relative to it),
# centres of mass at mid-length: the part double_pendulum.yaml includes.
coordinates: [a1, a2]
frames:
  L1: {parent: ground, angle: a1}
  L2: {parent: L1, angle: a2, origin: [l, 0]}
bodies:
  link1: {frame: L1, mass: m, com: [l/2, 0], inertia: J}
  link2: {frame: L2, mass: m, com: [l/2, 0], inertia: J}
points:
  tip: {frame: L2, at: [l, 0]}
