mechanism: five_bar_like
parameters:
  l1: 0.25
  l2: 0.25
  lg1: 0.1
  lg2: 0.12
  m1: 1.0
  m_leg: 0.8
  Jz1: 0.006
  Jz2: 0.005
  d: 0.2
  g: 9.81
gravity: [0, -g]
parts:
  rr_arm: {include: parts/arm.yaml}
  slider:
    coordinates: [s]
    frames:
      S: {parent: ground, offset: s}
    points:
      end: {frame: S, at: [w, 0]}
subsystems:
  effector:
    coordinates: [x, y]
    frames:
      E: {parent: ground, origin: [x, y]}
    points:
      P: {frame: E}
  leg1:
    part: rr_arm
    coordinates: {th1: th11, th2: th12}
    parameters: {m2: m_leg}
    base: {origin: [-d/2, 0]}
  leg2:
    part: rr_arm
    coordinates: {th2: th22, th1: th21}
    parameters: {m2: 2*m_leg, l1: l1 + 0.01}
    base: {origin: [d/2, 0], angle: pi/6}
    points:
      mid: {frame: B1, at: [l1/2, 0]}
  rail:
    part: slider
    parameters: {w: 2*d}
couplings:
  - [leg1.tip, effector.P]
  - [leg2.tip, effector.P]
constraints:
  - s - x
independent: [x, y]
assembly:
  x: 0
  y: 0.3
  th11: 2.135
  th12: -d*8.86
  th21: pi/3
  s: 0
  th22: 1.2
