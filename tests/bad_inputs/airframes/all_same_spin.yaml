# expect: line=12 key=airframe.rotors text="yaw moment"
# a layout that cannot produce yaw: every rotor spins the same way
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {angle_deg: 45, arm_length: 0.17, spin: ccw}
    - {angle_deg: 135, arm_length: 0.17, spin: ccw}
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}
    - {angle_deg: -45, arm_length: 0.17, spin: ccw}
  moment_limits: [1.0, 1.0, 0.1]
