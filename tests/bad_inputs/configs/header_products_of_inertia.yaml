# expect: line=9 key=airframe.inertia text="diagonal inertia"
# a header (diagonal inertia only) for an airframe with products of inertia
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
output:
  header: out/bad_input.hpp
airframe:
  mass: 0.716
  inertia: [[0.007, 0.001, 0], [0.001, 0.007, 0], [0, 0, 0.012]]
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
