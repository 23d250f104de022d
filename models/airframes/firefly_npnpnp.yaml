# AscTec Firefly-like hexacopter, alternating NPNPNP layout: the vehicle of the paper's case 1
# (an experiment). Public values from the RotorS simulator (docs/airframes.md:
# ethz-asl/rotors_simulator, firefly.xacro and the controller file's whole-vehicle mass).
# Limits are the paper's case-1 experimental limits: 10000 rpm, T_i <= 9.37 N,
# |L|, |M| <= 2 N m, |N| <= 0.2 N m.
airframe:
  description: AscTec Firefly-like hexacopter, NPNPNP, paper case-1 limits
  mass: 1.56779                             # kg, whole vehicle (RotorS controller file)
  inertia: [0.0347563, 0.0458929, 0.0977]   # kg m^2
  rotor:
    thrust_coefficient: 8.54858e-06         # k_T, N/(rad/s)^2
    moment_constant: 0.016                  # c = k_D/k_T, m
    speed_max_rpm: 10000                    # paper, case 1
    thrust_max: 9.37                        # N, paper, case 1 (k_T w_max^2 = 9.375 N)
    time_constant: 0.0125                   # s, RotorS spin-up
  # Paper numbering (eq. 4, Fig. 1): N P N P N P = ccw cw ccw cw ccw cw, arms 0.215 m,
  # rotors 0.037 m above the centre of mass.
  rotors:
    - {angle_deg: 30, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: 90, arm_length: 0.215, height: 0.037, spin: P}
    - {angle_deg: 150, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: -150, arm_length: 0.215, height: 0.037, spin: P}
    - {angle_deg: -90, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: -30, arm_length: 0.215, height: 0.037, spin: P}
  moment_limits: [2.0, 2.0, 0.2]            # |L|, |M|, |N| N m, paper, case 1
  command_filter_tau: 0.01                  # s, section 3.4
