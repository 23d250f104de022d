# expect: line=10 key=requirements[0].focus text="low < high"
# inconsistent limits: a focus band with low > high
requirements:
  - id: "1"
    type: tracking
    from: r
    to: y
    response_time: 3
    dc_error: 1.0e-4
    focus: [1, 0.1]
