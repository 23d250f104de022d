# expect: line=3 key=design_gammas text="missing key"
# missing required key: design_gammas
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
loops:
  - {name: z, degree: 1}
