# expect: line=5 key=control_period text="control_period must be at most 0.1 s"
# out of range: a control period of a quarter second
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
control_period: 0.25
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
