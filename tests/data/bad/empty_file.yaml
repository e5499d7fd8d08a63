# expect: 1:1: error: file is empty: expected a mechanism description
