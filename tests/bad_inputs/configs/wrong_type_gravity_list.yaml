# expect: line=5 key=gravity text="expected a number"
# wrong type: a list for a number
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
gravity: [9.81]
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
