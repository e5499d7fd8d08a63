# expect: error: file is empty: expected a mechanism description
