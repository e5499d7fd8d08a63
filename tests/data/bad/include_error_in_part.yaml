# expect: parts/unknown_symbol.yaml:5:46: error: unknown symbol 'lg3' in expression
mechanism: m
parameters: {l1: 0.25}
parts:
  rr_arm: {include: parts/unknown_symbol.yaml}
subsystems:
  leg:
    part: rr_arm
