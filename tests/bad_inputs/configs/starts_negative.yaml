# expect: line=6 key=synthesis.starts text="starts must be between 0 and 1000"
# out of range: negative number of random starts
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
synthesis:
  starts: -1
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
