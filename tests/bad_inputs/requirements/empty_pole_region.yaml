# expect: line=7 key=requirements[0].max_frequency text="greater than min_decay"
# inconsistent limits: max_frequency below min_decay
requirements:
  - id: "3"
    type: poles
    min_decay: 1.5
    max_frequency: 1
