# expect: line=3 key=requirements text="missing key"
# missing required key: requirements (reported at the mapping that lacks it)
name: bad_input
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
