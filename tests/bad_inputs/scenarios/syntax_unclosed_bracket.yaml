# expect: line=6 text="syntax error"
# YAML syntax: an unclosed flow list
name: bad_input
airframe: hexa
duration_s: 10
reference: {type: hover, position: [0, 0, 1}
