# expect: line=6 key=loops text="expected a non-empty list of loops"
# wrong type: a mapping where a list of loops is expected
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops: {name: z, degree: 1}
