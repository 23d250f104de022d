# expect: line=6 key=design_gammas[2] text="gamma must be in [0, 1)"
# design fault level gamma = 1: no control authority left
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.5,
                1]
loops:
  - {name: z, degree: 1}
