# expect: line=10 key=wind.onset_s text="after the end of the run"
# a gust after the end of the run
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
wind:
  onset_s: 15
  duration_s: 1
  force_n: [1, 0, 0]
