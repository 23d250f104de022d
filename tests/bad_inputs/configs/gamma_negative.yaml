# expect: line=6 key=design_gammas[0] text="gamma must be in [0, 1)"
# a negative fault level
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  - -0.1
  - 0.2
loops:
  - {name: z, degree: 1}
