// Speed-residual FDD (section 3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_util.h"

namespace {
using namespace ftc_test;

TEST(FddSpeed, FirstStepMatchesTheFormulaAndConverges) {
  const double dt = 0.0025, tau_m = 0.0125, tau_f = 0.05;
  ftc::SpeedResidualFdd<double, 2> fdd(tau_m, tau_f, 50.0, dt);
  const double w0[2] = {500, 500};
  fdd.reset(w0);
  const double cmd[2] = {600, 600};
  const double gamma = 0.36;  // thrust loss: measured speed = sqrt(1 - gamma) model speed
  const double am = 1 - std::exp(-dt / tau_m), af = 1 - std::exp(-dt / tau_f);
  double model = 500 + am * (600 - 500);
  double meas[2] = {std::sqrt(1 - gamma) * model, model};
  ASSERT_TRUE(fdd.update(cmd, meas).clean());
  const double raw = 1 - (meas[0] / model) * (meas[0] / model);
  EXPECT_NEAR(fdd.model_speed()[0], model, kTightD);
  EXPECT_NEAR(fdd.lae()[0], af * raw, kTightD);
  EXPECT_NEAR(fdd.lae()[1], 0.0, kTightD);
  for (int k = 0; k < 2000; ++k) {
    model += am * (600 - model);
    meas[0] = std::sqrt(1 - gamma) * model;
    meas[1] = model;
    ASSERT_TRUE(fdd.update(cmd, meas).clean());
  }
  EXPECT_NEAR(fdd.lae()[0], gamma, kLooseD);
  EXPECT_NEAR(fdd.lae()[1], 0.0, kLooseD);
}

TEST(FddSpeed, HoldsBelowMinimumSpeedAndOnNaN) {
  ftc::SpeedResidualFdd<float, 2> fdd(0.0125f, 0.05f, 50.0f, 0.0025f);
  const float w0[2] = {10, 300};
  fdd.reset(w0);
  const float cmd[2] = {10, 300};
  const float meas[2] = {0, std::numeric_limits<float>::quiet_NaN()};
  const ftc::Status st = fdd.update(cmd, meas);
  EXPECT_TRUE(st.ok());
  EXPECT_TRUE(st.has(ftc::StatusBit::kNonFiniteMeasurement));
  EXPECT_NEAR(D(fdd.lae()[0]), 0.0, kTightF);  // 10 rad/s < 50: no information
  EXPECT_NEAR(D(fdd.lae()[1]), 0.0, kTightF);  // NaN: held
}

}  // namespace
