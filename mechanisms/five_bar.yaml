mechanism: five_bar
summary: Five-bar (5R) linkage, two RR legs joined at the end-effector (docs/method.md §4.2)
parameters:          # SI units; the leg parameters of the reference cases (docs/method.md §7)
  l1: 0.25           # proximal link length (base joint to elbow)
  l2: 0.25           # distal link length (elbow to the end-effector joint)
  lg1: 0.10
  lg2: 0.12
  m1: 1.0
  m2: 0.8
  Jz1: 0.006
  Jz2: 0.005
  mP: 0              # end-effector point mass (massless in the paper)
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
  leg2:
    part: rr_arm
    coordinates: {th1: th21, th2: th22}
    base: {origin: [d/2, 0]}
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
