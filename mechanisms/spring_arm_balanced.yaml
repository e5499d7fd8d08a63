mechanism: spring_arm_balanced
summary: One-link arm balanced by a zero-free-length spring (k a b = m g l)
parameters:     # SI units
  m: 1.5        # the link's mass, its centre of mass at l along it
  l: 0.2
  J: 0.02       # central moment of inertia
  a: 0.1        # the spring's fixed end, at a above the joint
  b: 0.15       # its moving end, at b along the link
  k: 150        # balance: solved for (the default is off the solution, 196.2)
  g: 9.81
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th]
    frames:
      B: {parent: ground, angle: th}
    bodies:
      link: {frame: B, mass: m, com: [l, 0], inertia: J}
    points:
      A: {frame: ground, at: [0, a]}
      P: {frame: B, at: [b, 0]}
      tip: {frame: B, at: [2*l, 0]}
    forces:
      lift: {type: spring, between: [A, P], k: k, L0: 0}   # zero free length
actuators: {tau: th}
balance: [k]    # the stiffness that makes gravity and the spring do no work together
