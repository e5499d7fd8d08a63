mechanism: rr_balanced
summary: rr arm with counter-masses placed by static balancing (the paper's eqs. 57-64)
parameters:          # SI units; the parameter set of the reference cases (docs/method.md §7)
  l1: 0.25
  l2: 0.25
  lg1: 0.10
  lg2: 0.12
  m1: 1.0
  m2: 0.8
  Jz1: 0.006
  Jz2: 0.005
  M1: 2.5            # counter-mass on link 1, at L1 along it
  M2: 1.2            # counter-mass on link 2, at L2 along it
  L1: -0.15          # balance: solved for (the defaults are those of rr_masses)
  L2: -0.05
  g: 9.81
gravity: [0, -g]
parts:
  rr_arm: {include: parts/rr_arm.yaml}
subsystems:
  arm:
    part: rr_arm     # coordinates th1, th2 keep their names
    points:          # where the counter-masses are attached
      P1: {frame: B1, at: [L1, 0]}
      P2: {frame: B2, at: [L2, 0]}
  cm1:
    coordinates: [x1, y1]
    frames:
      F: {parent: ground, origin: [x1, y1]}
    masses:
      mass: {frame: F, mass: M1}
    points:
      at: {frame: F}
  cm2:
    coordinates: [x2, y2]
    frames:
      F: {parent: ground, origin: [x2, y2]}
    masses:
      mass: {frame: F, mass: M2}
    points:
      at: {frame: F}
couplings:
  - [arm.P1, cm1.at]
  - [arm.P2, cm2.at]
actuators: {tau1: th1, tau2: th2}
independent: [th1, th2]
balance: [L1, L2]    # L1, L2 such that gravity does no work in any posture
assembly:            # the counter-masses where the arm puts them at th1 = th2 = 0
  x1: L1
  y1: 0
  x2: l1 + L2
  y2: 0
