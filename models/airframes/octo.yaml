# A flat octocopter of our choice (not a specific product; the numbers are illustrative and
# plausible for a 2.5 kg vehicle): eight arms of 0.30 m at 22.5 + 45 k deg, alternating spins,
# the Firefly's rotors (k_T = 8.54858e-06 N/(rad/s)^2, c = 0.016 m, 838 rad/s, so
# T_i <= 6.0 N; hover needs 3.07 N a rotor, thrust-to-weight 1.96). Inertia of a symmetric
# flat frame (Izz a little below Ixx + Iyy). Moment limits: ours, well inside what the rotors
# can give (sum_i |y_i| T_max = 9.4 N m for L and M, 4 c T_max = 0.38 N m for N).
airframe:
  description: flat octocopter, alternating spins, Firefly rotors (our choice)
  mass: 2.5
  inertia: [0.06, 0.06, 0.11]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {angle_deg: 22.5, arm_length: 0.3, spin: ccw}
    - {angle_deg: 67.5, arm_length: 0.3, spin: cw}
    - {angle_deg: 112.5, arm_length: 0.3, spin: ccw}
    - {angle_deg: 157.5, arm_length: 0.3, spin: cw}
    - {angle_deg: -157.5, arm_length: 0.3, spin: ccw}
    - {angle_deg: -112.5, arm_length: 0.3, spin: cw}
    - {angle_deg: -67.5, arm_length: 0.3, spin: ccw}
    - {angle_deg: -22.5, arm_length: 0.3, spin: cw}
  moment_limits: [3.0, 3.0, 0.3]
  command_filter_tau: 0.01
