# expect: line=10 key=initial.position text="above the ground"
# an initial position below the ground
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
initial:
  position: [0, 0, -0.5]
