# expect: 3:13: error: file is not UTF-8 text (invalid byte 0xe9)
mechanism: rr
summary: café arm
subsystems: {arm: {coordinates: [th1]}}
