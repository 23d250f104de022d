# expect: line=5 text="syntax error"
# YAML syntax: an unclosed flow mapping
requirements:
  - {id: "3", type: poles, min_decay: 1.5
  - id: "4"
