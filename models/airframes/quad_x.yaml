# A Hummingbird-like quadcopter in the "x" layout: the same body and rotors as
# hummingbird_plus.yaml, arms at 45, 135, -135, -45 deg, diagonal rotors with the same spin.
# Its LAE -> LVE matrix is (1/4) 1_4 (the paper, section 3.3). Moment limits: ours, as for the
# "+" layout (max |L| = |M| = 4 (0.17 / sqrt 2) 6.0 N = 2.9 N m > 1 N m).
airframe:
  description: Hummingbird-like quadcopter, "x" layout
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {angle_deg: 45, arm_length: 0.17, spin: ccw}    # front left
    - {angle_deg: 135, arm_length: 0.17, spin: cw}    # back left
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}  # back right
    - {angle_deg: -45, arm_length: 0.17, spin: cw}    # front right
  moment_limits: [1.0, 1.0, 0.1]
  command_filter_tau: 0.01
