# expect: line=8 key=faults[0].rotor text="rotor index must be in 1..6"
# rotors are numbered from 1
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 0
    lae: 0.5
    onset_s: 2
