# expect: line=9 key=reference.radius text="must be positive"
# a circle of radius 0
name: bad_input
airframe: hexa
duration_s: 10
reference: 
  type: circle
  center: [0, 0, 1.5]
  radius: 0
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
