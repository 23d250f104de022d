# The paper's x-pitch loop (eq. 9 with integral action, gamma_M = 0) closed by the nominal
# gains K_x0 = [30.0 17.7 56.3 9.9], K_ix0 = 24.5 (poles -2.5, -2.25 +- 3.85j, -1.45 +- 1.65j
# up to the one-decimal rounding of the printed gains), from the reference x_r to x.
# States: [x, xdot, theta, q, e_I]; g = 9.81.
#   A = A_a - B_a [Kx Kxdot Ktheta Kq -Ki]
A:
  - [0, 1, 0, 0, 0]
  - [0, 0, 9.81, 0, 0]
  - [0, 0, 0, 1, 0]
  - [-30.0, -17.7, -56.3, -9.9, 24.5]
  - [-1, 0, 0, 0, 0]
B: [[0], [0], [0], [0], [1]]
C: [[1, 0, 0, 0, 0]]
D: [[0]]
