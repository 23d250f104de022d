# expect: line=7 key=requirements[1].id text="duplicate requirement id"
# two requirements with one id
requirements:
  - id: "3"
    type: poles
    min_decay: 1.5
  - id: "3"
    type: poles
    min_damping: 0.6
