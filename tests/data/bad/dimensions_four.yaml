# expect: 3:13: error: dimensions must be 2 (planar) or 3 (spatial), got '4'
mechanism: arm
dimensions: 4
subsystems: {}
