# A part whose expression names a symbol that is neither a coordinate nor a parameter.
coordinates: [th1, th2]
frames:
  B1: {parent: ground, angle: th1}
  B2: {parent: B1, angle: th2, origin: [l1 + lg3, 0]}
