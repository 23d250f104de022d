# expect: line=9 key=step_s text="at most 0.01 s"
# an integration step above 10 ms
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
step_s: 0.05
