#pragma once
// The control allocation matrix B_CA of the paper's eq. (4), v = B_CA u, from the rotor
// geometry:
//
//     v = [T L M N]^T,  u = [T_1 ... T_n]^T,   column i of B_CA:
//         T:  1               (thrust along +z_b)
//         L:  y_i             (roll moment of a thrust T_i at [x_i y_i z_i]: (r_i x T_i z_b)_x)
//         M: -x_i             ((r_i x T_i z_b)_y)
//         N: -sign(w_i) c     (reaction torque M_i = -sign(w_i) k_D w_i^2 = -sign(w_i) c T_i,
//                              c = k_D / k_T; sign(w_i) = +1 for a ccw rotor, airframe.h)
//
// Checked against the paper: the NPNPNP hexacopter (arms at 30, 90, 150, -150, -90, -30 deg,
// spins ccw, cw, ...) gives the printed
//     [1 1 1 1 1 1; d/2 d d/2 -d/2 -d -d/2; -d sqrt3/2 0 d sqrt3/2 d sqrt3/2 0 -d sqrt3/2;
//      -c c -c c -c c]
// and the "+" quadcopter (0, 90, 180, -90 deg, ccw, cw, ccw, cw) gives
//     [1 1 1 1; 0 d 0 -d; -d 0 d 0; -c c -c c]  (tests/airframe/control_allocation_test.cc).
// The rotor heights z_i do not enter: a thrust along z_b has no moment arm along z_b.

#include <Eigen/Dense>

#include "synth/airframe/airframe.h"

namespace ftc::airframe {

// 4 x n matrix, rows T, L, M, N (eq. 4). Negative zeros are written as +0.
Eigen::MatrixXd ControlAllocationMatrix(const Airframe& airframe);

}  // namespace ftc::airframe
