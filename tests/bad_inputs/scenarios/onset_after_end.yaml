# expect: line=10 key=faults[0].onset_s text="after the end of the run"
# a fault after the end of the run
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - rotor: 1
    lae: 0.5
    onset_s: 12
