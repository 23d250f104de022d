# expect: line=7 key=design_gammas.to text="gamma must be in [0, 1)"
# a gamma range ending at 1
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  from: 0
  to: 1
  count: 5
loops:
  - {name: z, degree: 1}
