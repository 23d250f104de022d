# expect: line=5 key=gravity text="at most 100"
# out of range: gravity of 1000 m/s^2
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
gravity: 1000
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
