# A double pendulum whose links come from an included part: test data for mechsim given a
# description's path (tests/compiled_description_test.cpp); not a built-in mechanism.
mechanism: double_pendulum
summary: Two uniform links of length l, hinged at the origin and to each other
parameters: {l: 0.3, m: 0.5, J: 0.00375, g: 9.81}   # J = m l^2 / 12
gravity: [0, -g]
parts:
  links: {include: parts/link_pair.yaml}
subsystems:
  pendulum:
    part: links
    coordinates: {a1: th1, a2: th2}
actuators: {tau1: th1, tau2: th2}
