# Paper case 2 (Table 4, section 5.2): NNPPNP hexacopter (AscTec Firefly limits: 838 rad/s,
# about 6.0 N a rotor), hover at 1 m, total loss of rotor 1 at 5 s and of rotor 3 at 10 s.
name: case2
airframe: hexa_nnppnp
controller: ftc
fdd: runtime
duration_s: 20
step_s: 0.001
motor_dynamics: true
reference:
  type: hover
  position: [0, 0, 1]
  yaw: 0
faults:
  - {rotor: 1, total: true, onset_s: 5}
  - {rotor: 3, total: true, onset_s: 10}
