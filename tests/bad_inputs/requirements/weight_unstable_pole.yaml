# expect: line=10 key=requirements[0].weight.poles[0] text="open left half plane"
# a weight pole in the right half plane
requirements:
  - id: "5"
    type: gain
    from: d
    to: y
    weight:
      poles:
        - 2
      gain: 1
