#pragma once
// Loss of actuator effectiveness (LAE, gamma_i per rotor) -> loss of virtual control
// effectiveness (LVE, [gamma_T gamma_L gamma_M gamma_N]), the paper's eqs. (11) and (12)
// generalised to any rotor layout (docs/decisions.md):
//
//     gamma_j = sum_i |B_ji| gamma_i / sum_i |B_ji|,   W_ji = |B_ji| / sum_i |B_ji|,
//
// for each row j (T, L, M, N) of B_CA: the fraction of virtual input j that the lost rotors
// carried. It reproduces eq. (11) for the NPNPNP hexacopter ([1/6 ...; 1/8 1/4 1/8 1/8 1/4 1/8;
// 1/4 0 1/4 1/4 0 1/4; 1/6 ...]), eq. (12) for the "+" quadcopter and (1/4) 1_4 for the "x"
// quadcopter. The runtime has the same formula (runtime/include/ftc/lve.h,
// derive_lae_to_lve); the header carries the matrix. A row of zeros stays zero (the airframe
// checks reject such a B_CA anyway: rank < 4).

#include <Eigen/Dense>

namespace ftc::airframe {

Eigen::MatrixXd LaeToLveMatrix(const Eigen::MatrixXd& bca);

}  // namespace ftc::airframe
