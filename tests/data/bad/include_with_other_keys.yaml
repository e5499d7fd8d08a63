# expect: 5:37: error: unknown key 'frames' in part 'rr_arm' (a part given by include: has no other key)
mechanism: m
parameters: {l1: 0.25}
parts:
  rr_arm: {include: parts/arm.yaml, frames: {}}
subsystems:
  leg:
    part: rr_arm
