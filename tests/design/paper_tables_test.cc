// The paper's Tables 2 and 3 (x-pitch), reproduced by scoring its published gains
// (models/paper_gains.yaml) against its requirements as systune read them
// (requirements/medium_multicopter.yaml, docs/goals.md "Readings") on its own loop models
// (eqs. 8-9: no motor lag, no command filter, continuous time: models/hexa.yaml with its
// motor lag removed).
//
// Tolerances: Table 2 within 0.05 and Table 3's rows within 0.1 (the paper prints two digits
// from gains printed to one decimal; our K_0 is placed exactly at the nominal poles). The
// printed values and ours are listed side by side in docs/goals.md.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "synth/config/design_config.h"
#include "synth/config/gains_file.h"
#include "synth/design/evaluation.h"

namespace ftc::design {
namespace {

const std::string kRoot = FTC_SOURCE_DIR;
constexpr double kTable2Tol = 0.05;
constexpr double kTable3Tol = 0.1;

const Evaluation& PaperScores() {
  static const Evaluation e = [] {
    config::DesignConfig config = config::LoadDesignConfig(kRoot + "/models/hexa.yaml");
    // The paper's own models (eqs. 8-9), whatever the committed design adds to them.
    config.command_filter_tau = 0.0;
    config.motor_tau = 0.0;
    config.control_period = 0.0;
    const control::GainSchedule gains = config::LoadGainsFile(kRoot + "/models/paper_gains.yaml");
    return EvaluateDesign(config, gains);
  }();
  return e;
}

const LoopEvaluation& Loop(const std::string& name) {
  for (const auto& l : PaperScores().loops) {
    if (l.loop == name) return l;
  }
  ADD_FAILURE() << "no loop " << name;
  return PaperScores().loops.front();
}

TEST(PaperTables, Table2XPitchAllSevenRequirements) {
  // Table 2 of the paper: requirement -> H-infinity norm.
  const std::map<std::string, double> printed = {{"1", 1.18}, {"2", 0.93}, {"3", 1.19}, {"4", 0.6},
                                                 {"5", 0.25}, {"6", 1.0},  {"7", 0.44}};
  const LoopEvaluation& x = Loop("x_pitch");
  ASSERT_EQ(x.goals.size(), printed.size());
  for (const GoalRow& g : x.goals) {
    ASSERT_TRUE(printed.count(g.id)) << g.id;
    EXPECT_NEAR(g.worst, printed.at(g.id), kTable2Tol) << "requirement " << g.id;
  }
}

TEST(PaperTables, Table3XPitchFtcAndNominalRows) {
  // Table 3 of the paper (gamma_M: nominal, FTC); inf = unstable.
  struct Column {
    double gamma, nominal, ftc;
  };
  const double inf = INFINITY;
  const Column printed[] = {{0.0, 1.19, 1.19}, {0.1, 1.43, 1.16}, {0.2, 1.80, 1.14},
                            {0.4, 3.71, 1.18}, {0.6, inf, 1.11},  {0.8, inf, 1.19},
                            {0.9, inf, 3.69},  {1.0, inf, inf}};
  const LoopEvaluation& x = Loop("x_pitch");
  ASSERT_EQ(x.table3.size(), std::size(printed));
  for (std::size_t i = 0; i < x.table3.size(); ++i) {
    const Table3Entry& t = x.table3[i];
    const Column& c = printed[i];
    ASSERT_NEAR(t.gamma, c.gamma, 1e-12);
    if (std::isinf(c.nominal)) {
      EXPECT_TRUE(std::isinf(t.nominal)) << c.gamma;
    } else {
      EXPECT_NEAR(t.nominal, c.nominal, kTable3Tol) << c.gamma;
    }
    if (std::isinf(c.ftc)) {
      EXPECT_TRUE(std::isinf(t.scheduled)) << c.gamma;
    } else {
      EXPECT_NEAR(t.scheduled, c.ftc, kTable3Tol) << c.gamma;
    }
  }
}

TEST(PaperTables, FloorsOfTheVacuousReadings) {
  // Requirements 4 and 6 sit at their floors on every loop and model: 4 at alpha_target / 2 =
  // (GM - 1)/(GM + 1) = 0.599 for 12 dB (a lossless loop L = K_rate (1 - gamma)/s), 6 at the
  // DC value 1 of T_{n_e -> y} = -T_{r -> y} under the weight W2(0) = 1. docs/goals.md says
  // why these are the paper's numbers and what they leave unconstrained.
  const double gm = std::pow(10.0, 12.0 / 20.0);
  for (const LoopEvaluation& l : PaperScores().loops) {
    for (const GoalRow& g : l.goals) {
      if (g.id == "4" || g.id == "4zpsi") {
        for (double v : g.per_point) EXPECT_NEAR(v, (gm - 1) / (gm + 1), 1e-6) << l.loop;
      }
      // psi's T_{r->y} peaks above 1 with the paper's gains (requirement 2 there: 1.09), so
      // its requirement 6 is above the floor.
      if (g.id == "6" && l.loop != "psi") {
        for (double v : g.per_point) EXPECT_NEAR(v, 1.0, 1e-3) << l.loop;
      }
    }
  }
}

}  // namespace
}  // namespace ftc::design
