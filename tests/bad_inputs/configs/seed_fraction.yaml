# expect: line=6 key=synthesis.seed text="expected an integer"
# wrong type: a fractional seed
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
synthesis:
  seed: 1.5
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
