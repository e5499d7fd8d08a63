# expect: 11:38: error: coordinate 'a' belongs to subsystem 'left'; the angle of frame 'R' may only use coordinates of subsystem 'right'
mechanism: two
subsystems:
  left:
    coordinates: [a]
    frames:
      L: {parent: ground, angle: a}
  right:
    coordinates: [b]
    frames:
      R: {parent: ground, angle: b + a}
