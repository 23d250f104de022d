// The synthetic heat plants (synth/benchmark/heat_plant.h): the spectrum the header states,
// against dense eigenvalues (lti::Poles).
#include "synth/benchmark/heat_plant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "synth/lti/poles.h"

namespace ftc::benchmark {
namespace {

TEST(HeatPlant, EigenvaluesAreTheStatedFormulaWithOneUnstable) {
  // Every eigenvalue real and equal to -2c - 0.19 + 2 sqrt(c (c + 0.5)) cos(k pi / (n + 1))
  // (1e-9 relative to the spectral scale 4c, the accuracy of a dense nonsymmetric
  // eigensolver on this well-conditioned tridiagonal), exactly one of them positive.
  for (int n : {30, 60, 120}) {
    const SparseLftPlant p = HeatPlant(n);
    ASSERT_EQ(p.nx(), n);
    const Eigen::VectorXcd ev = lti::Poles(Eigen::MatrixXd(p.A));
    const double h = (n + 1) / 31.0, c = 10.0 * h * h;
    std::vector<double> got, want;
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      EXPECT_LE(std::abs(ev(i).imag()), 1e-9 * 4.0 * c) << n;
      got.push_back(ev(i).real());
    }
    for (int k = 1; k <= n; ++k) {
      want.push_back(-2.0 * c - 0.19 +
                     2.0 * std::sqrt(c * (c + 0.5)) * std::cos(k * M_PI / (n + 1)));
    }
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    for (int k = 0; k < n; ++k) EXPECT_NEAR(got[k], want[k], 1e-9 * 4.0 * c) << n << " " << k;
    EXPECT_EQ(std::count_if(got.begin(), got.end(), [](double x) { return x > 0.0; }), 1) << n;
  }
  EXPECT_THROW(HeatPlant(11), std::invalid_argument);
}

TEST(HeatPlant, OscillatorAddsItsPairAndKeepsTheStencil) {
  const SparseLftPlant p = HeatPlantWithOscillator(30, 0.5, 60.0);
  ASSERT_EQ(p.nx(), 32);
  EXPECT_EQ(p.nw(), 32);
  EXPECT_EQ(p.nz(), 34);
  // The spectrum: the pair 0.5 +- 60j (1e-9) and the 30 real eigenvalues of HeatPlant(30)
  // (1e-9 relative to the spectral scale 40).
  const Eigen::VectorXcd ev = lti::Poles(Eigen::MatrixXd(p.A));
  const Eigen::VectorXcd stencil = lti::Poles(Eigen::MatrixXd(HeatPlant(30).A));
  int pair = 0;
  std::vector<double> real, want;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(std::abs(ev(i).imag()) - 60.0) < 1e-9 && std::abs(ev(i).real() - 0.5) < 1e-9) {
      ++pair;
    } else {
      real.push_back(ev(i).real());
    }
  }
  EXPECT_EQ(pair, 2);
  for (Eigen::Index i = 0; i < stencil.size(); ++i) want.push_back(stencil(i).real());
  ASSERT_EQ(real.size(), want.size());
  std::sort(real.begin(), real.end());
  std::sort(want.begin(), want.end());
  for (std::size_t k = 0; k < real.size(); ++k) EXPECT_NEAR(real[k], want[k], 1e-9 * 40.0) << k;
}

}  // namespace
}  // namespace ftc::benchmark
