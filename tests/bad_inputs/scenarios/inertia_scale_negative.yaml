# expect: line=10 key=uncertainty.inertia_scale text="every scale must be > 0"
# a negative inertia scale
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
uncertainty:
  inertia_scale: [1, -1, 1]
