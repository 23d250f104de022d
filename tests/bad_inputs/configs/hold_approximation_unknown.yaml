# expect: line=6 key=hold_approximation text="expected pade1 or pade2"
# a hold model that does not exist
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
control_period: 0.0025
hold_approximation: exact
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
