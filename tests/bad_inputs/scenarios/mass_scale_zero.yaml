# expect: line=10 key=uncertainty.mass_scale text="must be positive"
# a massless vehicle in the uncertainty section
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
uncertainty:
  mass_scale: 0
