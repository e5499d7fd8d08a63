# expect: 15:5: error: 3 constraint equations for 2 coordinates: the constraints leave no coordinate independent
mechanism: too_many_constraints
parameters: {m: 1, g: 9.81}
gravity: [0, -g]
subsystems:
  p:
    coordinates: [x, y]
    frames:
      F: {parent: ground, origin: [x, y]}
    masses:
      mass: {frame: F, mass: m}
constraints:
  - x - 1
  - y - 1
  - x + y - 2
