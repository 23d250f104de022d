# expect: line=8 key=design_gammas.count text="count must be between 1 and 10000"
# a gamma range with no points
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  from: 0
  to: 0.8
  count: 0
loops:
  - {name: z, degree: 1}
