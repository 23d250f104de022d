# expect: line=7 key=faults text="expected a list of faults"
# wrong type: faults as a mapping
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults: {rotor: 1, lae: 0.5, onset_s: 2}
