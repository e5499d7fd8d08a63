# The proximal link of delta_rods.yaml alone: delta_leg.yaml without the rod's half at the elbow
# (delta_rods.yaml's rods are bodies of their own). Turns about y of its base frame, pointing
# radially outwards along x at th = 0 and downwards for th > 0. Symbols that are not coordinates
# (R, la, lga, ma, Jax, Ja) are delta_rods.yaml's parameters.
coordinates: [th]
frames:
  arm: {parent: ground, origin: [R, 0, 0], axis: y, angle: th}
bodies:
  link: {frame: arm, mass: ma, com: [lga, 0, 0], inertia: {xx: Jax, yy: Ja, zz: Ja}}
points:
  elbow: {frame: arm, at: [la, 0, 0]}
