# A distal rod of delta_rods.yaml as a rigid body: a solid cylinder of mass mb, length lb and
# radius rb, free in space but for its two ends. Its top end is at (ex, ey, ez) in the base frame
# of its leg; it turns about x by a, then about its own y by b, and hangs along -z of the turned
# frame, so that a = b = 0 is straight down. The two angles are a universal joint at the top: the
# rod has no spin of its own about its axis (its spin inertia, mb rb^2 / 2, is 1/4000 of the
# inertia across it). The angles are singular only for a horizontal rod (cos b = 0), which a
# Delta's workspace never reaches.
coordinates: [ex, ey, ez, a, b]
frames:
  top: {parent: ground, origin: [ex, ey, ez]}
  swing: {parent: top, axis: x, angle: a}
  rod: {parent: swing, axis: y, angle: b}
bodies:
  rod: {frame: rod, mass: mb, com: [0, 0, -lb/2], inertia: {xx: mb*(lb^2/12 + rb^2/4), yy: mb*(lb^2/12 + rb^2/4), zz: mb*rb^2/2}}
points:
  top: {frame: rod, at: [0, 0, 0]}
  bottom: {frame: rod, at: [0, 0, -lb]}
