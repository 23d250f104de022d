#pragma once
// Quantities derived from an airframe's data alone (no gains): what the runtime needs for its
// allocation, fault map and mapping.
//
//   bca         B_CA, 4 x n, eq. (4)                           (control_allocation.h)
//   bca_pinv    B_CA^+, n x 4, eq. (5)                         (pseudo_inverse.h)
//   lae_to_lve  W, 4 x n, eqs. (11)-(12) generalised           (lae_to_lve.h)
//   upsilon0    Upsilon_0 = diag(m, I_b), 4 x 4, eq. (7)       (I_b the full 3 x 3 inertia)

#include <Eigen/Dense>

#include "synth/airframe/airframe.h"

namespace ftc::airframe {

struct AirframeDerived {
  Eigen::MatrixXd bca;
  Eigen::MatrixXd bca_pinv;
  Eigen::MatrixXd lae_to_lve;
  Eigen::Matrix4d upsilon0 = Eigen::Matrix4d::Zero();
};

// Upsilon_0 = blockdiag(m, I_b) of eq. (7).
Eigen::Matrix4d NominalMapping(const Airframe& airframe);

// Throws std::invalid_argument if FindAirframeProblems finds a problem.
AirframeDerived DeriveAirframe(const Airframe& airframe);

}  // namespace ftc::airframe
