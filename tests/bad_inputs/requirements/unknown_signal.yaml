# expect: line=7 key=requirements[0].to text="unknown signal 'x'"
# a signal the loop models do not have
requirements:
  - id: "2"
    type: overshoot
    from: r
    to: x
    max_percent: 1
