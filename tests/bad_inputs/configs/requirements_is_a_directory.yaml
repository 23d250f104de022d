# expect: line=4 key=requirements text="not a regular file"
# requirements naming a folder
name: bad_input
requirements: ../requirements
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
