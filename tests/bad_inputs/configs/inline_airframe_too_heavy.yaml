# expect: line=6 key=airframe.mass text="too heavy for the rotors"
# an inline airframe too heavy to hover on its rotors
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe:
  mass: 5.0
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {angle_deg: 45, arm_length: 0.17, spin: ccw}
    - {angle_deg: 135, arm_length: 0.17, spin: cw}
    - {angle_deg: -135, arm_length: 0.17, spin: ccw}
    - {angle_deg: -45, arm_length: 0.17, spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
