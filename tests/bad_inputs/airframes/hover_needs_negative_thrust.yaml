# expect: line=14 key=airframe.rotors[2] text="asks rotor 3"
# centre of mass far outside the rotors: hover needs a negative thrust
airframe:
  mass: 0.716
  inertia: [0.007, 0.007, 0.012]
  rotor:
    thrust_coefficient: 8.54858e-06
    moment_constant: 0.016
    speed_max: 838
    time_constant: 0.0125
  rotors:
    - {position: [-0.05, 0.17, 0], spin: ccw}
    - {position: [-0.05, -0.17, 0], spin: cw}
    - {position: [-0.3, -0.17, 0], spin: ccw}
    - {position: [-0.3, 0.17, 0], spin: cw}
  moment_limits: [1.0, 1.0, 0.1]
