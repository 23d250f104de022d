# expect: line=8 key=requirements[0].response_time text="must be in [0.001, 10000] s"
# out of range: a response time of 1e9 s
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    response_time: 1e9
    dc_error: 1.0e-4
