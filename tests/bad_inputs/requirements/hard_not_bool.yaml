# expect: line=6 key=requirements[0].hard text="expected true or false"
# wrong type: yes for a boolean
requirements:
  - id: "3"
    type: poles
    hard: yes
    min_decay: 1.5
