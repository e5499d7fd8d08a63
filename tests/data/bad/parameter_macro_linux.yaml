# expect: 4:3: error: 'linux' is a macro of GCC and Clang in GNU mode (-std=gnu++20) and cannot name a parameter
mechanism: rr
parameters:
  linux: 1
subsystems:
  arm:
    coordinates: [th1]
