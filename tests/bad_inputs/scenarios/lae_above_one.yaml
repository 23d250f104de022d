# expect: line=9 key=faults[0].lae text="must be in [0, 1]"
# out of range: LAE above 1
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 1
    lae: 1.2
    onset_s: 2
