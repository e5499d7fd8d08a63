# expect: 2:12: error: 'class' is a C++ keyword and cannot name a mechanism
mechanism: class
subsystems:
  arm:
    coordinates: [th1]
