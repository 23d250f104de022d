# expect: line=5 key=duraton_s text="did you mean 'duration_s'?"
# unknown key, a typo of duration_s
name: bad_input
airframe: hexa
duraton_s: 10
reference: {type: hover, position: [0, 0, 1]}
