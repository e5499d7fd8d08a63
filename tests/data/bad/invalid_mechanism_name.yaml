# expect: 2:12: error: '2-link arm' is not a valid mechanism name (letters, digits and '_', not starting with a digit)
mechanism: 2-link arm
subsystems:
  arm:
    coordinates: [th1]
