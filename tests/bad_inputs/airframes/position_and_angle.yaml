# expect: line=13 key=airframe.rotors[0].angle_deg text="not both"
# a rotor placed two ways
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - position: [0.12, 0.12, 0]
      angle_deg: 45
      spin: ccw
    - {angle_deg: 135, arm_length: 0.17, spin: cw}
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}
    - {angle_deg: -45, arm_length: 0.17, spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
