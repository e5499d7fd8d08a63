# expect: 25:1: error: the constraints do not determine the dependent coordinates [x, u] from the independent ones [y, s, w]: their Jacobian with respect to [x, u] is singular; choose other independent coordinates
# The coupling's second row involves no dependent coordinate and u is in no constraint: A° splits
# into blocks that are not square.
mechanism: dependent_in_no_constraint
parameters: {m: 1, J: 0.01, l: 0.2, g: 9.81}
gravity: [0, -g]
subsystems:
  a:
    coordinates: [x, y, u]
    frames:
      F: {parent: ground, origin: [x, y]}
      G: {parent: F, angle: u}
    bodies:
      arm: {frame: G, mass: m, com: [l, 0], inertia: J}
    points:
      P: {frame: F}
  b:
    coordinates: [s, w]
    frames:
      H: {parent: ground, origin: [s, w]}
    points:
      Q: {frame: H}
couplings:
  - [a.P, b.Q]
independent: [y, s, w]
assembly: {x: 0, u: 0}
