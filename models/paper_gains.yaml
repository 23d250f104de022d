# The scheduled gains published in the paper (section 5), in the paper's convention
# u = -K x + K_i e_I: each row is one coefficient K_j = [K_1 ... K_n, K_i] of
# K(gamma) = sum_j K_j gamma^j.
# y-roll: the paper prints gamma_L^2 on its second term but says the y-roll, z and psi
# surfaces are affine; read as affine in gamma_L (docs/errata.md).
name: paper
loops:
  x_pitch:   # [Kx Kxdot Ktheta Kq | Kix], gamma_M
    - [30.0, 17.7, 56.3, 9.9, 24.5]
    - [11.4, 17.4, 54.8, 12.2, -3.0]
    - [-6.6, -5.3, 46.3, 22.9, -3.3]
  y_roll:    # [Ky Kydot Kphi Kp | Kiy], gamma_L
    - [-27.6, -15.4, 51.0, 9.3, -21.4]
    - [-80.8, -50.4, 156.0, 29.0, -61.6]
  z:         # [Kz Kzdot | Kiz], gamma_T
    - [9.6, 4.4, 8.0]
    - [7.8, 8.2, 2.8]
  psi:       # [Kpsi Kr | Kipsi], gamma_N
    - [5.1, 3.2, 3.2]
    - [7.1, 5.7, 4.5]
