# expect: parts/nested.yaml:3:1: error: a part is one subsystem body and cannot include other parts ('parts' in part 'nested')
mechanism: m
parts:
  nested: {include: parts/nested.yaml}
subsystems:
  a:
    part: nested
