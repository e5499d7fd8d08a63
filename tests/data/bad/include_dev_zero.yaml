# expect: 4:21: error: include '/dev/zero' is not a regular file (it is a character device)
mechanism: m
parts:
  rr_arm: {include: /dev/zero}
subsystems:
  leg:
    part: rr_arm
