mechanism: delta_rods
summary: >-
  Delta robot with its distal rods as rigid bodies: delta.yaml's legs and platform, each rod a
  solid cylinder hanging from its elbow and holding the platform joint (two couplings), instead of
  a distance constraint with the rod's mass lumped at its ends
dimensions: 3
parameters:          # SI units; delta.yaml's, and the rods' radius
  R: 0.20            # base radius: base centre to a proximal joint axis
  r: 0.05            # platform radius: platform centre to a rod's platform joint
  la: 0.30           # proximal link: joint to elbow
  lb: 0.80           # distal rod: elbow to platform joint
  ma: 0.80           # proximal link mass, centre of mass at lga on the link
  lga: 0.15
  Jax: 0.0005        # proximal link's central inertia: about its own axis,
  Ja: 0.0060         # and about the two axes across it
  mb: 0.20           # distal rod mass, a solid cylinder
  rb: 0.005          # distal rod radius
  mp: 0.50           # platform (with its payload)
  g: 9.81
gravity: [0, 0, -g]
parts:
  arm: {include: parts/delta_arm.yaml}
  rod: {include: parts/delta_rod.yaml}
subsystems:
  platform:          # translates only: its coordinates are its centre's
    coordinates: [x, y, z]
    frames:
      P: {parent: ground, origin: [x, y, z]}
    masses:
      body: {frame: P, mass: mp}
    points:
      A1: {frame: P, at: [r, 0, 0]}
      A2: {frame: P, at: [r*cos(2*pi/3), r*sin(2*pi/3), 0]}
      A3: {frame: P, at: [r*cos(4*pi/3), r*sin(4*pi/3), 0]}
  leg1: {part: arm, coordinates: {th: th1}}
  leg2: {part: arm, coordinates: {th: th2}, base: {axis: z, angle: 2*pi/3}}
  leg3: {part: arm, coordinates: {th: th3}, base: {axis: z, angle: 4*pi/3}}
  # Each rod in its leg's base frame, so that the three are alike.
  rod1: {part: rod, coordinates: {ex: ex1, ey: ey1, ez: ez1, a: a1, b: b1}}
  rod2: {part: rod, coordinates: {ex: ex2, ey: ey2, ez: ez2, a: a2, b: b2}, base: {axis: z, angle: 2*pi/3}}
  rod3: {part: rod, coordinates: {ex: ex3, ey: ey3, ez: ez3, a: a3, b: b3}, base: {axis: z, angle: 4*pi/3}}
couplings:           # each rod's top at its elbow, its bottom at its platform joint
  - [rod1.top, leg1.elbow]
  - [rod1.bottom, platform.A1]
  - [rod2.top, leg2.elbow]
  - [rod2.bottom, platform.A2]
  - [rod3.top, leg3.elbow]
  - [rod3.bottom, platform.A3]
actuators: {tau1: th1, tau2: th2, tau3: th3}
independent: [x, y, z]
assembly:            # elbows out, the platform 0.83 m below the base (delta.yaml's pose)
  x: 0
  y: 0
  z: -0.83
  th1: 0.5
  th2: 0.5
  th3: 0.5
  ex1: 0.46
  ey1: 0
  ez1: -0.14
  a1: 0
  b1: 0.54
  ex2: 0.46
  ey2: 0
  ez2: -0.14
  a2: 0
  b2: 0.54
  ex3: 0.46
  ey3: 0
  ez3: -0.14
  a3: 0
  b3: 0.54
