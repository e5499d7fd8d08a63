# expect: 4:21: error: cannot open include 'parts/x.yaml': No such file or directory
mechanism: m
parts:
  rr_arm: {include: parts/x.yaml}
subsystems:
  leg:
    part: rr_arm
