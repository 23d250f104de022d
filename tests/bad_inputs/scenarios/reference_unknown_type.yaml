# expect: line=7 key=reference.type text="unknown reference type"
# a reference that is neither hover nor circle
name: bad_input
airframe: hexa
duration_s: 10
reference: 
  type: figure8
  position: [0, 0, 1]
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
