# expect: line=9 key=faults[0].lae text="finite"
# not a number: NaN LAE
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 1
    lae: nan
    onset_s: 2
