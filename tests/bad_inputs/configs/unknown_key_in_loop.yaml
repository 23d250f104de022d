# expect: line=8 key=loops[0].degre text="did you mean 'degree'?"
# unknown key inside a loop
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
    degre: 1
