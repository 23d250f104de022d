#include "synth/airframe/lae_to_lve.h"

namespace ftc::airframe {

Eigen::MatrixXd LaeToLveMatrix(const Eigen::MatrixXd& bca) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(bca.rows(), bca.cols());
  for (Eigen::Index j = 0; j < bca.rows(); ++j) {
    double sum = 0.0;  // sum_i |B_ji|, summed left to right as the runtime does
    for (Eigen::Index i = 0; i < bca.cols(); ++i) sum += std::abs(bca(j, i));
    if (sum == 0.0) continue;
    for (Eigen::Index i = 0; i < bca.cols(); ++i) w(j, i) = std::abs(bca(j, i)) / sum;
  }
  return w;
}

}  // namespace ftc::airframe
