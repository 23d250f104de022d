# expect: line=6 text="syntax error"
# YAML syntax: a row indented under a sibling row
loops:
  z:
    - [9.6, 4.4, 8.0]
      - [7.8, 8.2, 2.8]
