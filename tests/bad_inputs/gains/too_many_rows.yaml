# expect: line=15 key=loops.psi text="at most 7 coefficient rows"
# a gain surface of degree 7 (a block list is reported where it begins)
loops:
  x_pitch:
    - [30.0, 17.7, 56.3, 9.9, 24.5]
    - [11.4, 17.4, 54.8, 12.2, -3.0]
    - [-6.6, -5.3, 46.3, 22.9, -3.3]
  y_roll:
    - [-27.6, -15.4, 51.0, 9.3, -21.4]
    - [-80.8, -50.4, 156.0, 29.0, -61.6]
  z:
    - [9.6, 4.4, 8.0]
    - [7.8, 8.2, 2.8]
  psi:
    - [5.1, 3.2, 3.2]
    - [7.1, 5.7, 4.5]
    - [0, 0, 0]
    - [0, 0, 0]
    - [0, 0, 0]
    - [0, 0, 0]
    - [0, 0, 0]
    - [0, 0, 0]
