mechanism: five_bar_springs
summary: Five-bar whose legs are balanced by zero-free-length springs, a payload at the effector
parameters:          # SI units; the legs of five_bar_balanced, without counter-masses
  l1: 0.25           # proximal link length (base joint to elbow)
  l2: 0.25           # distal link length (elbow to the end-effector joint)
  lg1: 0.10
  lg2: 0.12
  m1: 1.0
  m2: 0.8
  Jz1: 0.006
  Jz2: 0.005
  mP: 0.5            # end-effector point mass, shared by the legs
  d: 0.2             # distance between the two base joints
  a: 0.15            # each leg's springs 1 and 2 start at a above its base joint
  b: 0.1             # spring 1 ends on link 1 at b from the base joint
  c: 0.25            # spring 2 ends on link 2 at c from the elbow
  h: 0.1             # spring 3 joins link 1 at h from the base joint ...
  f: 0.1             # ... to link 2 at f behind the elbow
  k11: 100           # balance: the six stiffnesses are solved for
  k12: 100
  k13: 100
  k21: 100
  k22: 100
  k23: 100
  g: 9.81
gravity: [0, -g]
parts:
  rr_arm: {include: parts/rr_arm.yaml}
subsystems:
  effector:
    coordinates: [x, y]
    frames:
      E: {parent: ground, origin: [x, y]}
    masses:
      mass: {frame: E, mass: mP}
    points:
      P: {frame: E}
  leg1:
    part: rr_arm
    coordinates: {th1: th11, th2: th12}
    base: {origin: [-d/2, 0]}
    points:
      A: {frame: base, at: [0, a]}
      S1: {frame: B1, at: [b, 0]}
      S2: {frame: B2, at: [c, 0]}
      S3a: {frame: B1, at: [h, 0]}
      S3b: {frame: B2, at: [-f, 0]}
  leg2:
    part: rr_arm
    coordinates: {th1: th21, th2: th22}
    base: {origin: [d/2, 0]}
    points:
      A: {frame: base, at: [0, a]}
      S1: {frame: B1, at: [b, 0]}
      S2: {frame: B2, at: [c, 0]}
      S3a: {frame: B1, at: [h, 0]}
      S3b: {frame: B2, at: [-f, 0]}
forces:               # within each leg: spring 1 holds link 1, springs 2 and 3 link 2
  s11: {type: spring, between: [leg1.A, leg1.S1], k: k11}
  s12: {type: spring, between: [leg1.A, leg1.S2], k: k12}
  s13: {type: spring, between: [leg1.S3a, leg1.S3b], k: k13}
  s21: {type: spring, between: [leg2.A, leg2.S1], k: k21}
  s22: {type: spring, between: [leg2.A, leg2.S2], k: k22}
  s23: {type: spring, between: [leg2.S3a, leg2.S3b], k: k23}
couplings:
  - [effector.P, leg1.tip]
  - [effector.P, leg2.tip]
actuators: {tau1: th11, tau2: th21}
independent: [x, y]
assembly:            # elbows out, effector above the base line
  x: 0
  y: 0.3
  th11: 2.135
  th12: -1.772
  th21: 1.006
  th22: 1.772
balance: [k11, k12, k13, k21, k22, k23]   # the payload is shared equally between the legs
