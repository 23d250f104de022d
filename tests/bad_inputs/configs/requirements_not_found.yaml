# expect: line=4 key=requirements text="requirements file not found"
# a requirements file that does not exist
name: bad_input
requirements: no_such_requirements.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
