# expect: line=5 key=gravity text="finite"
# not a number: NaN
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
gravity: nan
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
