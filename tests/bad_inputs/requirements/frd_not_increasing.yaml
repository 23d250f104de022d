# expect: line=13 key=requirements[0].max_gain.frequencies[2] text="strictly increasing"
# frequencies of a gain profile out of order
requirements:
  - id: "5"
    type: gain
    from: d
    to: y
    max_gain:
      gains: [0.01, 0.01, 1]
      frequencies:
        - 0
        - 1
        - 0.1
