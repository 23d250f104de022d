# expect: line=5 key=duration_s text="finite"
# an endless run
name: bad_input
airframe: hexa
duration_s: inf
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
