# expect: line=8 key=requirements[0].loops[1] text="unknown loop 'yaw'"
# a requirement for a loop that does not exist
requirements:
  - id: "3"
    type: poles
    loops:
      - z
      - yaw
    min_decay: 1.5
