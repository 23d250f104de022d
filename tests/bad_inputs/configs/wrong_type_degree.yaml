# expect: line=8 key=loops[0].degree text="expected an integer"
# wrong type: a word for an integer
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: two
