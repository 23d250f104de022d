# Beyond the paper: an x quadcopter holding [2, 1, 1.5] at a 1 rad heading, rotor 2 ramping to
# 0.4 LAE over 4 s from 5 s, a 3 s gust of [2, -1, 0] N from 12 s, and sensor noise.
name: quad_x_ramp_wind
airframe: quad_x
controller: ftc
fdd: runtime
duration_s: 25
reference: {type: hover, position: [2, 1, 1.5], yaw: 1.0}
faults:
  - {rotor: 2, lae: 0.4, onset_s: 5, ramp_s: 4}
wind: {onset_s: 12, duration_s: 3, force_n: [2, -1, 0]}
noise: {seed: 7, position_m: 0.01, velocity_mps: 0.02, attitude_rad: 0.003, rate_radps: 0.01, rotor_speed_radps: 3}
