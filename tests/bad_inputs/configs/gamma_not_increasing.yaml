# expect: line=8 key=design_gammas[2] text="strictly increasing"
# fault levels out of order
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  - 0
  - 0.4
  - 0.2
loops:
  - {name: z, degree: 1}
