# expect: line=5 key=command_filter_tau text="must not be negative"
# a negative time constant
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
command_filter_tau: -0.01
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
