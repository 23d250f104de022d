# Open loop of the paper's nominal x-pitch design broken at the plant input (pitch moment),
# L(s) = K_aug (sI - A_a)^-1 B_a with K_aug = [30.0 17.7 56.3 9.9 -24.5]: the system whose
# margins `ftcsynth lti` reports (negative feedback u = -L e).
A:
  - [0, 1, 0, 0, 0]
  - [0, 0, 9.81, 0, 0]
  - [0, 0, 0, 1, 0]
  - [0, 0, 0, 0, 0]
  - [-1, 0, 0, 0, 0]
B: [[0], [0], [0], [1], [0]]
C: [[30.0, 17.7, 56.3, 9.9, -24.5]]
D: [[0]]
