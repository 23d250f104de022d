# expect: line=4 key=requirements text="expected at least one requirements file"
# an empty list of requirements files
name: bad_input
requirements: []
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
