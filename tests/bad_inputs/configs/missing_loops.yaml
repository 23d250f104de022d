# expect: line=3 key=loops text="missing key"
# missing required key: loops
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
