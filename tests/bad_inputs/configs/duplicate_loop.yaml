# expect: line=8 key=loops[1].name text="duplicate loop"
# the same loop twice
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
  - {name: z, degree: 2}
