# expect: line=4 key=gain text="unknown key"
# unknown top-level key
name: bad
gain: 2
loops:
  x_pitch:
    - [30.0, 17.7, 56.3, 9.9, 24.5]
    - [11.4, 17.4, 54.8, 12.2, -3.0]
    - [-6.6, -5.3, 46.3, 22.9, -3.3]
