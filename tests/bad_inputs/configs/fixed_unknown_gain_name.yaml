# expect: line=12 key=loops[0].fixed[0].entries.Kw text="unknown gain name"
# an entry naming a gain the loop does not have
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degree: 1
    fixed:
      - power: 0
        entries:
          Kw: 0
