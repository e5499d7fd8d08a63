# A part file that tries to include parts of its own.
coordinates: [q]
parts:
  other: {include: arm.yaml}
frames:
  F: {parent: ground, angle: q}
