# expect: 2:12: error: 'std' would hide namespace std inside the mechanism's namespace and cannot name a mechanism
mechanism: std
subsystems:
  arm:
    coordinates: [th1]
