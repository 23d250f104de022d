# expect: line=3 key=name text="it names output files"
# a name that would put the CSV in another folder
name: ../../bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
