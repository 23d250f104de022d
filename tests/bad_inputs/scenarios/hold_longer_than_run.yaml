# expect: line=10 key=recovery.hold_s text="shorter than the run"
# a recovery hold time longer than the run
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1]}
faults:
  - {rotor: 1, lae: 0.5, onset_s: 2}
recovery:
  hold_s: 20
