# expect: line=4 key=airframe text="unknown airframe"
# an airframe not in the registry
name: bad_input
airframe: hexacopter
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
