# expect: 5:1: error: invalid YAML: tabs cannot indent; use spaces
mechanism: rr
subsystems:
  arm:
	coordinates: [th1]
