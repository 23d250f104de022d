# expect: line=4 key=airframe.rotor text="missing key"
# missing required key: the rotor data
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotors:
    - {angle_deg: 45, arm_length: 0.17, spin: ccw}
    - {angle_deg: 135, arm_length: 0.17, spin: cw}
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}
    - {angle_deg: -45, arm_length: 0.17, spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
