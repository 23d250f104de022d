# expect: line=5 key=gravity text="expected a number"
# not finite: YAML infinity
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
gravity: .inf
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
