# expect: 3:10: error: summary must be one line of text; it contains the control character 0x0a
mechanism: rr
summary: "Two-link arm\n#error injected"
parameters:          # SI units; the defaults are the parameter set of the reference cases (docs/method.md §7)
  l1: 0.25           # link 1 length (joint 1 to joint 2)
  l2: 0.25           # link 2 length (joint 2 to the tip)
  lg1: 0.10          # joint 1 to the CoM of link 1
  lg2: 0.12          # joint 2 to the CoM of link 2
  m1: 1.0
  m2: 0.8
  Jz1: 0.006         # central moments of inertia about z
  Jz2: 0.005
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2]              # th2 is relative to link 1
    speeds: {w1: th1', w2: th1' + th2'}  # the paper's p# = [wz1, wz2]: absolute angular velocities
    frames:
      B1: {parent: ground, angle: th1, origin: [0, 0]}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: Jz2}
    points:
      tip: {frame: B2, at: [l2, 0]}
actuators: {tau1: th1, tau2: th2}
