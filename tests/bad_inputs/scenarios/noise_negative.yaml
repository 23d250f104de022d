# expect: line=11 key=noise.position_m text="must not be negative"
# a negative standard deviation
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
noise:
  seed: 1
  position_m: -0.01
