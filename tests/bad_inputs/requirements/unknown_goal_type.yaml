# expect: line=6 key=requirements[0].type text="unknown goal type"
# a goal type that does not exist
name: bad requirements
requirements:
  - id: "1"
    type: trackin
    from: r
    to: y
    response_time: 3
    dc_error: 1.0e-4
