# expect: 14:1: error: independent lists 2 coordinates, but the 1 constraint equation leaves 1 of the 2 coordinates free: list 1 independent coordinate
mechanism: count_mismatch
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
  - x + y - 1
independent: [x, y]
