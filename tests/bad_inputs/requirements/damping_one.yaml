# expect: line=6 key=requirements[0].min_damping text="below 1"
# out of range: minimum damping 1
requirements:
  - id: "3"
    type: poles
    min_damping: 1
    min_decay: 1.5
