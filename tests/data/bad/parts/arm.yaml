# A valid arm part for the bad descriptions that include it.
coordinates: [th1, th2]
frames:
  B1: {parent: ground, angle: th1}
  B2: {parent: B1, angle: th2, origin: [l1, 0]}
bodies:
  link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
points:
  tip: {frame: B2, at: [l1, 0]}
