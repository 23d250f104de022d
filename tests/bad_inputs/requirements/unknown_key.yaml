# expect: line=8 key=requirements[0].respone_time text="did you mean 'response_time'?"
# unknown key in a tracking goal, a typo
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    respone_time: 3
    dc_error: 1.0e-4
