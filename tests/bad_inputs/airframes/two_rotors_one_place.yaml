# expect: line=15 key=airframe.rotors[3] text="at the place of rotor 1"
# two rotors at one place (0.5 mm apart)
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {position: [0.12, 0.12, 0], spin: ccw}
    - {angle_deg: 135, arm_length: 0.17, spin: cw}
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}
    - {position: [0.1205, 0.12, 0], spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
