// Flight as the judge of the tuned gains: every committed tuned header flies the verification
// fault set (sim/fault_set.h: 5 n + 9 faults for n rotors, FTC with the runtime FDD and motor
// lag) beside the paper's published gains on the same airframe (generated/paper_*.hpp), and
//   - survives every fault that the paper's gains survive (no crash),
//   - with a mean maximum position error (over the faults the paper's gains survive) no larger
//     than theirs, and at most 0.9 times theirs on the hexacopter of the paper's case 1.
// The per-fault table is printed, so that a failing verdict says what was flown.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/airframes.h"
#include "sim/fault_set.h"

namespace ftc::sim {
namespace {

struct Comparison {
  int faults = 0;
  int paper_survived = 0;
  int tuned_survived = 0;
  int lost = 0;  // faults the paper's gains survive and the tuned ones do not
  double paper_mean_max_error = 0.0;
  double tuned_mean_max_error = 0.0;
};

Comparison Compare(const std::string& tuned, const std::string& paper) {
  const AirframeEntry* a = FindAirframe(tuned);
  const AirframeEntry* b = FindAirframe(paper);
  EXPECT_NE(a, nullptr) << tuned;
  EXPECT_NE(b, nullptr) << paper;
  Comparison c;
  if (a == nullptr || b == nullptr) return c;
  EXPECT_EQ(a->num_rotors, b->num_rotors);
  const auto ta = FlyFaultSet(VerificationFaultSet(tuned, a->num_rotors));
  const auto tb = FlyFaultSet(VerificationFaultSet(paper, b->num_rotors));
  c.faults = static_cast<int>(ta.size());
  std::printf("%-16s %28s %28s\n", tuned.c_str(), "tuned: crash max err (m)", "paper: crash max err (m)");
  int both = 0;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    const Metrics& m = ta[i].metrics;
    const Metrics& p = tb[i].metrics;
    std::printf("  %-14s %20d %7.3f %20d %7.3f\n", ta[i].name.c_str(), m.crashed,
                m.max_position_error_m, p.crashed, p.max_position_error_m);
    c.tuned_survived += !m.crashed;
    c.paper_survived += !p.crashed;
    if (!p.crashed) {
      if (m.crashed) ++c.lost;
      c.paper_mean_max_error += p.max_position_error_m;
      c.tuned_mean_max_error += m.max_position_error_m;
      ++both;
    }
  }
  if (both > 0) {
    c.paper_mean_max_error /= both;
    c.tuned_mean_max_error /= both;
  }
  std::printf("  %d faults: tuned survives %d, paper %d; mean max error over the paper's "
              "survivors: tuned %.3f m, paper %.3f m (ratio %.3f)\n",
              c.faults, c.tuned_survived, c.paper_survived, c.tuned_mean_max_error,
              c.paper_mean_max_error, c.tuned_mean_max_error / c.paper_mean_max_error);
  return c;
}

struct Case {
  const char* tuned;
  const char* paper;
  double bound;  // on the ratio of mean maximum errors, tuned / paper
};

class FlightAcceptance : public ::testing::TestWithParam<Case> {};

TEST_P(FlightAcceptance, TunedGainsFlyAtLeastAsWellAsThePapers) {
  const Case k = GetParam();
  const Comparison c = Compare(k.tuned, k.paper);
  ASSERT_GE(c.faults, 29);
  EXPECT_EQ(c.lost, 0) << "faults the paper's gains survive and the tuned ones do not";
  EXPECT_GE(c.tuned_survived, c.paper_survived);
  EXPECT_LE(c.tuned_mean_max_error, k.bound * c.paper_mean_max_error);
}

// No worse than the paper's gains everywhere, 0.9 times theirs on the paper's hexacopter.
INSTANTIATE_TEST_SUITE_P(Airframes, FlightAcceptance,
                         ::testing::Values(Case{"hexa", "paper_hexa", 0.9},
                                           Case{"hexa_nnppnp", "paper_hexa_nnppnp", 1.0},
                                           Case{"quad", "paper_quad", 1.0},
                                           Case{"quad_x", "paper_quad_x", 1.0},
                                           Case{"octo", "paper_octo", 1.0}),
                         [](const auto& info) { return std::string(info.param.tuned); });

}  // namespace
}  // namespace ftc::sim
