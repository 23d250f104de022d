// The Moore-Penrose pseudo-inverse (eq. 5): the four Penrose conditions and known cases.
#include "synth/airframe/pseudo_inverse.h"

#include <gtest/gtest.h>

#include <random>

#include "synth/airframe/control_allocation.h"
#include "test_airframes.h"

namespace ftc::airframe {
namespace {

// Penrose residuals, relative to ||A|| ||A^+|| (products of O(1e2) entries in double).
constexpr double kPenroseTol = 1e-12;

void ExpectPenrose(const Eigen::MatrixXd& a) {
  const Eigen::MatrixXd x = PseudoInverse(a);
  ASSERT_EQ(x.rows(), a.cols());
  ASSERT_EQ(x.cols(), a.rows());
  const double scale = std::max(1.0, a.norm() * x.norm());
  EXPECT_LE((a * x * a - a).norm(), kPenroseTol * scale * a.norm());
  EXPECT_LE((x * a * x - x).norm(), kPenroseTol * scale * x.norm());
  EXPECT_LE(((a * x).transpose() - a * x).norm(), kPenroseTol * scale);
  EXPECT_LE(((x * a).transpose() - x * a).norm(), kPenroseTol * scale);
}

TEST(PseudoInverse, PenroseConditionsForAllocationMatrices) {
  ExpectPenrose(ControlAllocationMatrix(test::PaperHexa()));
  ExpectPenrose(ControlAllocationMatrix(test::PaperPlusQuad()));
  ExpectPenrose(ControlAllocationMatrix(test::XQuad()));
}

TEST(PseudoInverse, PenroseConditionsForRandomAndRankDeficientMatrices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int cols = 4; cols <= 9; ++cols) {
    Eigen::MatrixXd a(4, cols);
    for (Eigen::Index k = 0; k < a.size(); ++k) a.data()[k] = n01(rng);
    ExpectPenrose(a);
    a.row(3) = 2.0 * a.row(1) - a.row(0);  // rank 3
    EXPECT_EQ(NumericalRank(a), 3);
    ExpectPenrose(a);
  }
}

TEST(PseudoInverse, FullRowRankIsRightInverse) {
  // For full row rank, B^+ = B^T (B B^T)^-1 and B B^+ = I.
  constexpr double kInverseTol = 1e-13;
  const Eigen::MatrixXd b = ControlAllocationMatrix(test::PaperHexa());
  const Eigen::MatrixXd x = PseudoInverse(b);
  EXPECT_LE((b * x - Eigen::Matrix4d::Identity()).norm(), kInverseTol);
  const Eigen::MatrixXd normal = b.transpose() * (b * b.transpose()).inverse();
  EXPECT_LE((x - normal).norm(), kInverseTol * x.norm());
  EXPECT_EQ(NumericalRank(b), 4);
}

}  // namespace
}  // namespace ftc::airframe
