# expect: line=7 key=design_gammas[1] text="gamma must be in [0, 1)"
# design fault level gamma > 1
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  - 0
  - 1.2
loops:
  - {name: z, degree: 1}
