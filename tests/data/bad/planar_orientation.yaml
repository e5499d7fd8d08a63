# expect: 11:65: error: body 'link1' has an orientation, but the description is planar; write 'dimensions: 3' at the top for a spatial mechanism
mechanism: rr
parameters: {lg1: 0.1, m1: 1.0, Jz1: 0.006, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1]
    frames:
      B1: {parent: ground, angle: th1}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1, orientation: {axis: x, angle: 1}}
