# expect: line=12 key=airframe.rotors text="no roll moment"
# a layout on the body x axis: no roll moment
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {position: [0.17, 0, 0], spin: ccw}
    - {position: [0.34, 0, 0], spin: cw}
    - {position: [-0.17, 0, 0], spin: ccw}
    - {position: [-0.34, 0, 0], spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
