# expect: 3:15: error: invalid YAML: ',' outside a flow collection ([...] or {...})
# a comma after a top-level quoted scalar: yaml-cpp 0.7's LoadAll never returned (fuzz_description)
"mechanism: x",
