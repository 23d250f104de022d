# AscTec Firefly-like hexacopter with the NNPPNP layout of the paper's case 2 (a RotorS
# simulation with rotors 1 and 3 lost). Same body and rotors as firefly_npnpnp.yaml, but the
# Firefly's own rotor limits, as in RotorS: 838 rad/s, so T_i <= k_T 838^2 = 6.0 N. With those
# the four remaining rotors hold hover after losing rotors 1 and 3 with a small margin
# (docs/airframes.md). The paper gives no moment limits for case 2; we keep
# case 1's (reachable: max |L| = 2.58 N m, max |N| = 0.29 N m with 6 N rotors).
airframe:
  description: AscTec Firefly-like hexacopter, NNPPNP, RotorS rotor limits
  mass: 1.56779
  inertia: [0.0347563, 0.0458929, 0.0977]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838                          # rad/s (RotorS); thrust_max = k_T 838^2
    time_constant: 0.0125
  # N N P P N P = ccw ccw cw cw ccw cw (the paper's case-2 letters, rotor by rotor).
  rotors:
    - {angle_deg: 30, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: 90, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: 150, arm_length: 0.215, height: 0.037, spin: P}
    - {angle_deg: -150, arm_length: 0.215, height: 0.037, spin: P}
    - {angle_deg: -90, arm_length: 0.215, height: 0.037, spin: N}
    - {angle_deg: -30, arm_length: 0.215, height: 0.037, spin: P}
  moment_limits: [2.0, 2.0, 0.2]
  command_filter_tau: 0.01
