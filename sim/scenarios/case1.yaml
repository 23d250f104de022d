# Paper case 1 (Table 4, section 5.1): NPNPNP hexacopter (AscTec Firefly with the experiment's
# limits: 10000 rpm, T_i <= 9.37 N, |L|,|M| <= 2 N m, |N| <= 0.2 N m), hover at 1 m, LAE 0.2 on
# rotor 1 and 0.9 on rotor 2 from t = 5 s (step faults on the speed commands, as in the paper).
name: case1
airframe: hexa
controller: ftc
fdd: runtime          # the runtime's speed-residual FDD; true_lae feeds the true LAE
duration_s: 20
step_s: 0.001
motor_dynamics: true  # header time constant (RotorS 0.0125 s)
reference:
  type: hover
  position: [0, 0, 1]
  yaw: 0
faults:
  - {rotor: 1, lae: 0.2, onset_s: 5}
  - {rotor: 2, lae: 0.9, onset_s: 5}
