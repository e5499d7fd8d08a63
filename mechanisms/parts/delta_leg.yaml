# One leg of delta.yaml: the actuated proximal link, turning about y of its base frame (which
# delta.yaml turns about z to the leg's place), pointing radially outwards along x at th = 0 and
# downwards for th > 0. The half of the distal rod that is lumped at the elbow rides on it.
# Symbols that are not coordinates (R, la, lga, ma, Jax, Ja, mb) are delta.yaml's parameters.
coordinates: [th]
frames:
  arm: {parent: ground, origin: [R, 0, 0], axis: y, angle: th}
bodies:
  link: {frame: arm, mass: ma, com: [lga, 0, 0], inertia: {xx: Jax, yy: Ja, zz: Ja}}
masses:
  rod_half: {frame: arm, mass: mb/2, at: [la, 0, 0]}
points:
  elbow: {frame: arm, at: [la, 0, 0]}
