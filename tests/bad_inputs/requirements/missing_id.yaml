# expect: line=4 key=requirements[0].id text="missing key"
# a requirement without an id
requirements:
  - type: poles
    min_decay: 1
