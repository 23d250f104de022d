# expect: line=11 key=loops[0].fixed[0].nominal_poles text="conjugate"
# a complex nominal pole without its conjugate
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        nominal_poles: [-1, [-2, 1], -3]
