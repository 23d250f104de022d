# expect: line=10 key=loops[0].initial[0] text="expected 3 values"
# start values of the wrong length
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    initial:
      - [1, 2]
