# expect: 14:1: error: the constraints do not determine the dependent coordinates [y] from the independent ones [x]: their Jacobian with respect to [y] is singular; choose other independent coordinates
mechanism: singular_jacobian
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
independent: [x]
assembly: {y: 0}
