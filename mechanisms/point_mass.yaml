mechanism: point_mass
summary: A point mass moving in the vertical plane (the paper's eqs. 42-44)
parameters:
  m: 1.0
  g: 9.81
gravity: [0, -g]
subsystems:
  mass:
    coordinates: [x, y]
    frames:
      P: {parent: ground, origin: [x, y]}
    masses:
      particle: {frame: P, mass: m}
actuators: {fx: x, fy: y}
