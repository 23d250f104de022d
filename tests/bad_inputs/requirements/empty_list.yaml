# expect: line=4 key=requirements text="non-empty list"
# no requirements at all
name: nothing
requirements: []
