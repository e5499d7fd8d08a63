# expect: 5:1: error: file holds 2 YAML documents; a description is one
mechanism: rr
subsystems: {arm: {coordinates: [th1]}}
---
mechanism: other
