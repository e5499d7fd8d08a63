# expect: 4:3: error: '__LINE__' is reserved in C++ (names with '__' or starting with '_' and a capital letter) and cannot name a parameter
mechanism: rr
parameters:
  __LINE__: 1
subsystems:
  arm:
    coordinates: [th1]
