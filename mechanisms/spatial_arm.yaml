mechanism: spatial_arm
summary: Three-link spatial arm (base yaw, shoulder pitch, elbow pitch) with full inertia tensors
dimensions: 3
parameters:          # SI units
  h: 0.30            # shoulder height above the base joint
  l2: 0.35           # upper arm: shoulder to elbow
  l3: 0.30           # forearm: elbow to tip
  m1: 2.0            # base column (turns about z)
  c1z: 0.15
  I1xx: 0.0120
  I1yy: 0.0110
  I1zz: 0.0040
  I1xy: 0.0005
  I1xz: 0.0003
  I1yz: -0.0004
  m2: 1.5            # upper arm, centre of mass off its axis
  c2x: 0.17
  c2y: 0.010
  c2z: 0.020
  I2xx: 0.0020
  I2yy: 0.0160
  I2zz: 0.0150
  I2xy: 0.0008
  I2xz: -0.0006
  I2yz: 0.0002
  m3: 1.0            # forearm; its tensor is given in axes turned by a3 about x
  c3x: 0.14
  c3y: -0.010
  c3z: 0.015
  I3xx: 0.0012
  I3yy: 0.0090
  I3zz: 0.0085
  I3xy: -0.0004
  I3xz: 0.0003
  I3yz: 0.0005
  a3: 0.3
  g: 9.81
gravity: [0, 0, -g]
subsystems:
  arm:
    coordinates: [th1, th2, th3]     # th2, th3 pitch about y; th3 relative to the upper arm
    frames:
      base: {parent: ground, axis: z, angle: th1}
      upper: {parent: base, origin: [0, 0, h], axis: y, angle: th2}
      fore: {parent: upper, origin: [l2, 0, 0], axis: y, angle: th3}
    bodies:
      column:
        frame: base
        mass: m1
        com: [0, 0, c1z]
        inertia: {xx: I1xx, yy: I1yy, zz: I1zz, xy: I1xy, xz: I1xz, yz: I1yz}
      upper_arm:
        frame: upper
        mass: m2
        com: [c2x, c2y, c2z]
        inertia: {xx: I2xx, yy: I2yy, zz: I2zz, xy: I2xy, xz: I2xz, yz: I2yz}
      forearm:
        frame: fore
        mass: m3
        com: [c3x, c3y, c3z]
        inertia: {xx: I3xx, yy: I3yy, zz: I3zz, xy: I3xy, xz: I3xz, yz: I3yz}
        orientation: {axis: x, angle: a3}
    points:
      tip: {frame: fore, at: [l3, 0, 0]}
actuators: {tau1: th1, tau2: th2, tau3: th3}
