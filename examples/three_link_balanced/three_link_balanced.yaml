mechanism: three_link_balanced
summary: Three-link planar arm with a counter-mass on every link, placed by static balancing
parameters:          # SI units
  l1: 0.30           # link lengths (joint to joint; l3: joint 3 to the tip)
  l2: 0.25
  l3: 0.20
  lg1: 0.15          # joint to the link's centre of mass
  lg2: 0.12
  lg3: 0.10
  m1: 1.2
  m2: 0.9
  m3: 0.6
  Jz1: 0.009         # central moments of inertia about z
  Jz2: 0.0047
  Jz3: 0.002
  mP: 0              # payload at the tip (the balancing carries it)
  M1: 6.0            # counter-masses, on link i at L_i along it (negative: behind the joint)
  M2: 2.5
  M3: 0.8
  L1: -0.27          # balance: solved for; these defaults are the solution for mP = 0
  L2: -0.1832
  L3: -0.075
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2, th3]         # relative joint angles
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
      B3: {parent: B2, angle: th3, origin: [l2, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m2, com: [lg2, 0], inertia: Jz2}
      link3: {frame: B3, mass: m3, com: [lg3, 0], inertia: Jz3}
    masses:
      payload: {frame: B3, mass: mP, at: [l3, 0]}
      counter1: {frame: B1, mass: M1, at: [L1, 0]}
      counter2: {frame: B2, mass: M2, at: [L2, 0]}
      counter3: {frame: B3, mass: M3, at: [L3, 0]}
    points:
      tip: {frame: B3, at: [l3, 0]}
actuators: {tau1: th1, tau2: th2, tau3: th3}
balance: [L1, L2, L3]  # L1, L2, L3 such that gravity does no work in any posture
