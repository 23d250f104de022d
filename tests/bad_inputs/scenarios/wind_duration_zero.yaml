# expect: line=11 key=wind.duration_s text="must be positive"
# a gust of zero length
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
wind:
  onset_s: 5
  duration_s: 0
  force_n: [1, 0, 0]
