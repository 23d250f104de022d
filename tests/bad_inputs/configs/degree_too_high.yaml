# expect: line=8 key=loops[0].degree text="degree must be between 0 and 6"
# out of range: gain surface degree 7
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 7
