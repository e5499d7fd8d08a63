# expect: 2:12: error: 'arm\x00x' is not a valid mechanism name (letters, digits and '_', not starting with a digit)
mechanism: "arm\0x"
subsystems:
  arm:
    coordinates: [th1]
