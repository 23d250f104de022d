# expect: line=4 key=loops text="expected a mapping"
# wrong type: loops as a list (a block value is reported where it begins)
loops:
  - [9.6, 4.4, 8.0]
