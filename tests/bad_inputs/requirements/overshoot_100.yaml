# expect: line=8 key=requirements[0].max_percent text="below 100"
# out of range: 100 % overshoot
requirements:
  - id: "2"
    type: overshoot
    from: r
    to: y
    max_percent: 100
