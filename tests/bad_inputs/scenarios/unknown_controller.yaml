# expect: line=9 key=controller text="expected nominal, ftc or ftc+mrac"
# a controller that does not exist
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
controller: pid
