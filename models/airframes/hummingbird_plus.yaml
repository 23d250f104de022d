# AscTec Hummingbird-like quadcopter in the "+" layout (a small quadcopter like the paper's
# case 3). Public values from RotorS (docs/airframes.md): 0.716 kg whole
# vehicle, arms 0.17 m, the Firefly's rotors (838 rad/s, so T_i <= k_T 838^2 = 6.0 N).
# Rotor numbering and spins follow the paper's "+" matrix of eq. 4 (rotor 1 front ccw, 2 left
# cw, 3 back ccw, 4 right cw), which gives eq. 12; RotorS numbers its Hummingbird with the
# front rotor cw, i.e. every spin mirrored (this only flips the sign of B_CA's N row).
# The paper gives no moment limits for this vehicle: ours are about d T_max for L and M.
airframe:
  description: AscTec Hummingbird-like quadcopter, "+" layout of eq. 4/12
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {angle_deg: 0, arm_length: 0.17, spin: ccw}     # front
    - {angle_deg: 90, arm_length: 0.17, spin: cw}     # left
    - {angle_deg: 180, arm_length: 0.17, spin: ccw}   # back
    - {angle_deg: -90, arm_length: 0.17, spin: cw}    # right
  moment_limits: [1.0, 1.0, 0.1]
  command_filter_tau: 0.01
