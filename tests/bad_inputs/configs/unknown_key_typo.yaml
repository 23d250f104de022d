# expect: line=4 key=requirments text="did you mean 'requirements'?"
# unknown key, a typo of requirements
name: bad_input
requirments: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
