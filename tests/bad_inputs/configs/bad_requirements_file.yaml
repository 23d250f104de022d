# expect: line=6 key=requirements[0].type file=../requirements/unknown_goal_type.yaml text="unknown goal type"
# a good config whose requirements file is bad: the error names that file and its line
name: bad_input
requirements: ../requirements/unknown_goal_type.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
