# expect: line=8 key=reference.position text="not a key of a circle reference"
# a hover key in a circle reference
name: bad_input
airframe: hexa
duration_s: 10
reference: 
  type: circle
  position: [0, 0, 1.5]
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
