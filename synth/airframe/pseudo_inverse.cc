#include "synth/airframe/pseudo_inverse.h"

#include <algorithm>

namespace ftc::airframe {
namespace {

double Threshold(const Eigen::MatrixXd& a, const Eigen::VectorXd& s) {
  const double s_max = s.size() > 0 ? s.maxCoeff() : 0.0;
  return kPseudoInverseRankTol * static_cast<double>(std::max(a.rows(), a.cols())) * s_max;
}

}  // namespace

Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return Eigen::MatrixXd::Zero(a.cols(), a.rows());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double tol = Threshold(a, s);
  Eigen::VectorXd s_inv(s.size());
  for (Eigen::Index k = 0; k < s.size(); ++k) s_inv(k) = s(k) > tol ? 1.0 / s(k) : 0.0;
  // A^+ = V S^+ U^T
  return svd.matrixV() * s_inv.asDiagonal() * svd.matrixU().transpose();
}

int NumericalRank(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const Eigen::VectorXd& s = svd.singularValues();
  const double tol = Threshold(a, s);
  return static_cast<int>((s.array() > tol).count());
}

}  // namespace ftc::airframe
