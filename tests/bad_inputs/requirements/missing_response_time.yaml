# expect: line=4 key=requirements[0].response_time text="missing key"
# missing required key of a tracking goal
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    dc_error: 1.0e-4
