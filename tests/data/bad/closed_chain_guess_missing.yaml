# expect: 19:1: error: the closed chain's dependent coordinate 'th12' has no assembly guess (add it to assembly; the guess selects the assembly mode)
mechanism: m
parameters: {l1: 0.25, lg1: 0.1, m1: 1.0, Jz1: 0.006, d: 0.2, g: 9.81}
gravity: [0, -g]
parts:
  rr_arm: {include: parts/arm.yaml}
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
    base: {origin: [-d/2, 0]}
# the first of the keys that close the chain: constraints here, before couplings
constraints:
  - x + y - 0.3
couplings:
  - [effector.P, leg1.tip]
independent: [x]
assembly: {x: 0, y: 0.3, th11: 2.1}
