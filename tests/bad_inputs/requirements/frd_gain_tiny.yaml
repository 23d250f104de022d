# expect: line=10 key=requirements[0].max_gain.gains[0] text="must be in [1e-10, 1e+10]"
# out of range: a gain profile point of 1e-300
requirements:
  - id: "5"
    type: gain
    from: d
    to: y
    max_gain:
      gains:
        - 1e-300
        - 1
      frequencies: [0, 1]
