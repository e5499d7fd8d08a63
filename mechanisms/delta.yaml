mechanism: delta
summary: >-
  Delta robot: three actuated proximal links at 120 degrees on the base, each joined to the
  translating platform by a distal rod with a spherical joint at each end (a distance constraint);
  each rod's mass is lumped half at the elbow and half at the platform, the usual Delta model
dimensions: 3
parameters:          # SI units
  R: 0.20            # base radius: base centre to a proximal joint axis
  r: 0.05            # platform radius: platform centre to a rod's platform joint
  la: 0.30           # proximal link: joint to elbow
  lb: 0.80           # distal rod: elbow to platform joint
  ma: 0.80           # proximal link mass, centre of mass at lga on the link
  lga: 0.15
  Jax: 0.0005        # proximal link's central inertia: about its own axis,
  Ja: 0.0060         # and about the two axes across it
  mb: 0.20           # distal rod mass (half at each end)
  mp: 0.50           # platform (with its payload)
  g: 9.81
gravity: [0, 0, -g]
parts:
  leg: {include: parts/delta_leg.yaml}
subsystems:
  platform:          # translates only: its coordinates are its centre's
    coordinates: [x, y, z]
    frames:
      P: {parent: ground, origin: [x, y, z]}
    masses:
      body: {frame: P, mass: mp}
      rod1_half: {frame: P, mass: mb/2, at: [r, 0, 0]}
      rod2_half: {frame: P, mass: mb/2, at: [r*cos(2*pi/3), r*sin(2*pi/3), 0]}
      rod3_half: {frame: P, mass: mb/2, at: [r*cos(4*pi/3), r*sin(4*pi/3), 0]}
    points:
      A1: {frame: P, at: [r, 0, 0]}
      A2: {frame: P, at: [r*cos(2*pi/3), r*sin(2*pi/3), 0]}
      A3: {frame: P, at: [r*cos(4*pi/3), r*sin(4*pi/3), 0]}
  leg1: {part: leg, coordinates: {th: th1}}
  leg2: {part: leg, coordinates: {th: th2}, base: {axis: z, angle: 2*pi/3}}
  leg3: {part: leg, coordinates: {th: th3}, base: {axis: z, angle: 4*pi/3}}
distances:           # the distal rods: |elbow - platform joint| = lb
  - {between: [leg1.elbow, platform.A1], length: lb}
  - {between: [leg2.elbow, platform.A2], length: lb}
  - {between: [leg3.elbow, platform.A3], length: lb}
actuators: {tau1: th1, tau2: th2, tau3: th3}
independent: [x, y, z]
assembly:            # elbows out, the platform 0.83 m below the base
  x: 0
  y: 0
  z: -0.83
  th1: 0.5
  th2: 0.5
  th3: 0.5
