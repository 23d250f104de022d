# expect: line=7 key=loops[0].degree text="missing key"
# missing required key inside a loop: degree
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z}
