# expect: line=5 key=gravity text="must be positive"
# out of range: negative gravity
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
gravity: -9.81
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
