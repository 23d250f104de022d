# expect: line=3 key=name text="expected a string"
# wrong type: a mapping for a string
name: {first: bad}
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
