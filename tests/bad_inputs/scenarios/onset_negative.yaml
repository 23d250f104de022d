# expect: line=10 key=faults[0].onset_s text="must not be negative"
# a fault before the start
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 1
    lae: 0.5
    onset_s: -1
