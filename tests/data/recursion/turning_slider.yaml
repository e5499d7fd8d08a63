# A slider on an arm that turns about the ground's z, its centre of mass off the rail by h: the
# centripetal and Coriolis terms (work-free terms test: the textbook m r th'^2 and 2 m r r' th').
mechanism: turning_slider
parameters: {m: 0.8, h: 0.05, J: 0.01, g: 9.81}
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th, r]
    frames:
      A: {parent: ground, angle: th}
      S: {parent: A, offset: r, direction: [1, 0]}
    bodies:
      slider: {frame: S, mass: m, com: [0, h], inertia: J}
actuators: {tau: th, f: r}
