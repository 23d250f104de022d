# expect: line=9 key=control_period_s text="longer than the run"
# a control period longer than the run
name: bad_input
airframe: hexa
duration_s: 1
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 0.5}
control_period_s: 2
