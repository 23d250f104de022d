# expect: line=8 key=faults[0] text="exactly one of lae and total"
# a fault given as LAE and as total failure
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 1
    lae: 0.5
    total: true
    onset_s: 2
