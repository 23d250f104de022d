# expect: line=8 key=requirements[0].response_time text="must be positive"
# a negative response time
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    response_time: -3
    dc_error: 1.0e-4
