# expect: line=11 key=loops[0].fixed[0].gains text="expected 3 gains"
# a z-loop coefficient with 2 gains instead of 3
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        gains: [9.6, 4.4]
