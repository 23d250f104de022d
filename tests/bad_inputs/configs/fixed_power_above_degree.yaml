# expect: line=10 key=loops[0].fixed[0].power text="power must be between 0"
# a fixed coefficient of a power the surface does not have
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 2
        gains: [9.6, 4.4, 8.0]
