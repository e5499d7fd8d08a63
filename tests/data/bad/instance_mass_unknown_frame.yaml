# expect: 22:19: error: point mass 'M1' is on unknown frame 'B3'
mechanism: m
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, Jz1: 0.006, d: 0.2, g: 9.81}
gravity: [0, -g]
parts:
  rr_arm: {include: parts/arm.yaml}
subsystems:
  effector:
    coordinates: [x, y]
    frames:
      E: {parent: ground, origin: [x, y]}
    points:
      P: {frame: E}
  leg1:
    part: rr_arm
    coordinates: {th1: th11, th2: th12}
    base: {origin: [-d/2, 0]}
  leg2:
    part: rr_arm
    coordinates: {th1: th21, th2: th22}
    masses:
      M1: {frame: B3, mass: m1, at: [l1, 0]}
