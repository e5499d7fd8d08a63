# A two-link arm part for load_description_test (five_bar_like.yaml includes it twice).
coordinates: [th1, th2]
speeds: {w1: th1', w2: th1' + th2'}
frames:
  B2: {parent: B1, angle: th2, origin: [l1, 0]}
  B1: {parent: ground, angle: th1}
bodies:
  link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
  link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: Jz2}
points:
  tip: {frame: B2, at: [l2, 0]}
  pivot: {frame: ground}
