# Paper case 3 (Table 4, section 5.3): "+" quadcopter (Hummingbird) tracking
# [cos t, sin t, 1.5, 0] with LAE 0.35 on rotor 1 from t = 5 s, true mass 1.5 m0 and inertia
# 1.5 I0 while the controller's mapping keeps m0 and I0. Starts in hover at the first
# reference point (1, 0, 1.5).
name: case3
airframe: quad
controller: ftc+mrac
fdd: runtime
duration_s: 30
step_s: 0.001
motor_dynamics: true
uncertainty:
  mass_scale: 1.5
  inertia_scale: 1.5
reference:
  type: circle
  center: [0, 0, 1.5]
  radius: 1
  omega: 1
  yaw: 0
faults:
  - {rotor: 1, lae: 0.35, onset_s: 5}
