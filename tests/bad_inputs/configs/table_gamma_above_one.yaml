# expect: line=8 key=table_gammas[1] text="gamma must be in [0, 1]"
# a Table 3 column beyond total loss
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
table_gammas:
  - 0
  - 1.5
loops:
  - {name: z, degree: 1}
