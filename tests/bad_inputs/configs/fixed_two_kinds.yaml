# expect: line=10 key=loops[0].fixed[0] text="exactly one of 'gains', 'entries' and 'nominal_poles'"
# a fixed coefficient given two ways
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        gains: [9.6, 4.4, 8.0]
        entries: {Kz: 1}
