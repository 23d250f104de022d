# expect: line=11 key=loops[0].fixed[0].gains[1] text="at most 1e6 in magnitude"
# out of range: a fixed gain of 1e300
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        gains: [9.6, 1e300, 8.0]
