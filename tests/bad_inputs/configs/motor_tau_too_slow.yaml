# expect: line=5 key=motor_tau text="motor_tau must be at most 1 s"
# out of range: a motor time constant slower than any rotor
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
motor_tau: 2
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
