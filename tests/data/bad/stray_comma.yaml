# expect: 2:1: error: invalid YAML: ',' outside a flow collection ([...] or {...})
,
