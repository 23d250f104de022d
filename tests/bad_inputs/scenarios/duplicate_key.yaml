# expect: line=6 key=duration_s text="duplicate key"
# a key given twice
name: bad_input
airframe: hexa
duration_s: 10
duration_s: 20
reference: {type: hover, position: [0, 0, 1]}
