# expect: line=3 key=reference text="missing key"
# missing required key: reference
name: bad_input
airframe: hexa
duration_s: 10
