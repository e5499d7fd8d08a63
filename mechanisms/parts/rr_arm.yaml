# The two-link arm of rr.yaml as a part: one subsystem body, used by five_bar.yaml and
# rr_masses.yaml. No speeds: the coupled mechanisms use p = q'. Symbols that are not
# coordinates (l1, l2, lg1, lg2, m1, m2, Jz1, Jz2) are the including mechanism's parameters
# unless an instance maps them under parameters:.
coordinates: [th1, th2]              # th2 is relative to link 1
frames:
  B1: {parent: ground, angle: th1}
  B2: {parent: B1, angle: th2, origin: [l1, 0]}
bodies:
  link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
  link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: Jz2}
points:
  tip: {frame: B2, at: [l2, 0]}
