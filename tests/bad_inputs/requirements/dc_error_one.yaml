# expect: line=9 key=requirements[0].dc_error text="must be below 1"
# out of range: a steady-state error ratio of 1
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    response_time: 3
    dc_error: 1
