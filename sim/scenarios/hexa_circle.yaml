# Beyond the paper: the hexacopter on a 2 m circle at 0.5 rad/s, 20 % heavier and with more
# inertia than its header says, rotor 3 at 0.5 LAE from 8 s.
name: hexa_circle
airframe: hexa
controller: ftc
fdd: runtime
duration_s: 30
reference: {type: circle, center: [0, 0, 2], radius: 2, omega: 0.5, yaw: 0}
uncertainty: {mass_scale: 1.2, inertia_scale: [1.1, 1.1, 1.3]}
faults:
  - {rotor: 3, lae: 0.5, onset_s: 8}
