# expect: line=8 key=reference.position text="above the ground"
# a hover point below the ground
name: bad_input
airframe: hexa
duration_s: 10
reference: 
  type: hover
  position: [0, 0, -1]
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
