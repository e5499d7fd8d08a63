mechanism: five_bar_balanced
summary: Five-bar with counter-masses on both legs placed by static balancing (the paper's balanced 5R)
parameters:          # SI units; the leg parameters of the reference cases (docs/method.md §7)
  l1: 0.25           # proximal link length (base joint to elbow)
  l2: 0.25           # distal link length (elbow to the end-effector joint)
  lg1: 0.10
  lg2: 0.12
  m1: 1.0
  m2: 0.8
  Jz1: 0.006
  Jz2: 0.005
  mP: 0.5            # end-effector point mass: a real payload, which balancing must carry
  M11: 2.5           # counter-masses of leg 1: M11 on link 1 at L11, M12 on link 2 at L12
  M12: 1.2
  L11: -0.24         # balance: solved for (defaults: the balanced leg of docs/method.md §7)
  L12: -0.08
  M21: 2.5           # counter-masses of leg 2
  M22: 1.2
  L21: -0.24
  L22: -0.08
  d: 0.2             # distance between the two base joints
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
    masses:
      M11: {frame: B1, mass: M11, at: [L11, 0]}
      M12: {frame: B2, mass: M12, at: [L12, 0]}
  leg2:
    part: rr_arm
    coordinates: {th1: th21, th2: th22}
    base: {origin: [d/2, 0]}
    masses:
      M21: {frame: B1, mass: M21, at: [L21, 0]}
      M22: {frame: B2, mass: M22, at: [L22, 0]}
couplings:            # phi = P - tip: the paper's row signs, A = [[I, -J1, 0], [I, 0, -J2]]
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
balance: [L11, L12, L21, L22]   # a one-parameter family: the generator shares the payload
                                # equally between the legs (no fix: needed)
