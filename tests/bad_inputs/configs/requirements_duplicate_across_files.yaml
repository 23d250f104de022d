# expect: line=6 key=requirements[1] text="of this file is also in an earlier one"
# the same requirements file twice in the list: every id twice
name: bad_input
requirements:
  - ../../../requirements/medium_multicopter.yaml
  - ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
