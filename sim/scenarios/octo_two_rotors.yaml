# Beyond the paper: the octocopter loses rotor 1 entirely at 5 s, then rotor 4 degrades to
# 0.6 LAE over 3 s from 10 s; hover at 2 m.
name: octo_two_rotors
airframe: octo
controller: ftc
fdd: runtime
duration_s: 25
reference: {type: hover, position: [0, 0, 2], yaw: 0}
faults:
  - {rotor: 1, total: true, onset_s: 5}
  - {rotor: 4, lae: 0.6, onset_s: 10, ramp_s: 3}
