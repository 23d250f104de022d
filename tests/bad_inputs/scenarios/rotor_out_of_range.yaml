# expect: line=9 key=faults[1].rotor text="rotor index must be in 1..6"
# rotor 7 of a hexacopter
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
  - rotor: 7
    lae: 0.5
    onset_s: 2
