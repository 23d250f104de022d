# expect: line=13 key=loops[0].fixed[0].nominal_poles[1] text="nominal poles must be stable"
# a nominal pole in the right half plane
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        nominal_poles:
          - -1
          - 0.5
          - -2
