# expect: line=10 key=control_period_s text="whole multiple of step_s"
# a control period that is no whole number of steps
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
step_s: 0.001
control_period_s: 0.0025
