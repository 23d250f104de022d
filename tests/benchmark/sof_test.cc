// SolveSof (synth/benchmark/sof.h) and the COMPleib plants loader (lft_plant.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "synth/benchmark/heat_plant.h"
#include "synth/benchmark/lft_plant.h"
#include "synth/benchmark/sof.h"
#include "synth/goals/evaluation_memo.h"
#include "synth/io/input_error.h"
#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/interconnect.h"
#include "synth/lti/poles.h"

namespace ftc::benchmark {
namespace {

const std::string kPlants = FTC_SOURCE_DIR "/bench/compleib/data/plants.json";

LftPlant Plant(const std::string& name) {
  for (auto& p : LoadPlantsFile(kPlants)) {
    if (p.name == name) return p;
  }
  ADD_FAILURE() << "no plant " << name;
  return {};
}

// HIFOO 3.5 static-output-feedback norms, bench/compleib/data/hifoo_reference.txt (see
// bench/compleib/data/README.md; HIFOO 3.501, 3 random starts, seed 1, GNU Octave 7.3):
// AC2 0.1114893, HE1 0.15394412, REA1 0.9020322.
struct Reference {
  const char* name;
  double hifoo_norm;
};

class CompleibTest : public ::testing::TestWithParam<Reference> {};

TEST_P(CompleibTest, WithinOnePercentOfHifoo) {
  const Reference ref = GetParam();
  const SofResult r = SolveSof(Plant(ref.name), SofOptions{});
  ASSERT_TRUE(r.stable);
  EXPECT_LE(r.norm, 1.01 * ref.hifoo_norm) << ref.name;
  // The re-certified norm (lti::HinfNorm of lft(P, K)) is the tuner's certified value.
  EXPECT_NEAR(r.norm, r.tuner_norm, 1e-8 * r.norm) << ref.name;
}

INSTANTIATE_TEST_SUITE_P(Hifoo, CompleibTest,
                         ::testing::Values(Reference{"AC2", 0.1114893},
                                           Reference{"HE1", 0.15394412},
                                           Reference{"REA1", 0.9020322}),
                         [](const auto& info) { return std::string(info.param.name); });

bool SameBytes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(SolveSof, SameBytesAcrossRunsAndThreadCounts) {
  const LftPlant plant = Plant("HE1");
  SofOptions one;
  one.threads = 1;
  SofOptions two;
  two.threads = 2;
  const SofResult a = SolveSof(plant, one);
  const SofResult b = SolveSof(plant, one);
  const SofResult c = SolveSof(plant, two);
  EXPECT_TRUE(SameBytes(a.K, b.K));
  EXPECT_TRUE(SameBytes(a.K, c.K));
  EXPECT_EQ(a.norm, c.norm);
  EXPECT_EQ(a.best_start, c.best_start);
}

// The prune (sof.h): after cycle 0 every start has its value, and only starts within
// prune_ratio of the best continue. The best start of cycle 0 is never pruned and later cycles
// only accept improvements, so the result is never above the cycle-0-only result (no later
// cycles at all); and the prune reads every start's cycle-0 value, so the bytes of K do not
// depend on the thread count.
TEST(SolveSof, PruneNeverAboveTheCycleZeroBestAndSameBytesAcrossThreadCounts) {
  for (const char* name : {"HE1", "AC2"}) {
    const LftPlant plant = Plant(name);
    SofOptions cycle0;
    cycle0.threads = 1;
    cycle0.polish_cycles = 0;
    cycle0.restarts = 0;  // restarts start from the best point, which differs between the two
    SofOptions pruned;
    pruned.prune_ratio = 1.0;  // every start but the cycle-0 best stops after cycle 0
    pruned.threads = 1;
    pruned.restarts = 0;
    SofOptions pruned2 = pruned;
    pruned2.threads = 2;
    const SofResult r0 = SolveSof(plant, cycle0);
    const SofResult a = SolveSof(plant, pruned);
    const SofResult b = SolveSof(plant, pruned2);
    ASSERT_TRUE(r0.stable && a.stable) << name;
    EXPECT_LE(a.tuner_norm, r0.tuner_norm) << name;
    EXPECT_TRUE(SameBytes(a.K, b.K)) << name;
    EXPECT_EQ(a.best_start, b.best_start) << name;
  }
}

// Restarts (sof.h) only add candidates after the starts, and ties keep the lower index: the
// result is never above the one without them, and the same bytes for any thread count; where
// the starts agree they are skipped.
TEST(SolveSof, RestartsNeverWorseAndSameBytesAcrossThreadCounts) {
  for (const char* name : {"HE1", "REA1"}) {
    const LftPlant plant = Plant(name);
    SofOptions none;
    none.threads = 1;
    none.restarts = 0;
    SofOptions with = none;
    with.restarts = 3;
    with.restart_agreement = 0.0;  // restarts unless two starts end at exactly the best value
    SofOptions with2 = with;
    with2.threads = 2;
    const SofResult r0 = SolveSof(plant, none);
    const SofResult a = SolveSof(plant, with);
    const SofResult b = SolveSof(plant, with2);
    ASSERT_TRUE(r0.stable && a.stable) << name;
    EXPECT_LE(a.tuner_norm, r0.tuner_norm) << name;
    EXPECT_TRUE(SameBytes(a.K, b.K)) << name;
    EXPECT_EQ(a.best_start, b.best_start) << name;
    // With every stable start counted as agreeing, the restarts are skipped: the run without
    // restarts, byte for byte.
    SofOptions agree = with;
    agree.restart_agreement = 1e300;
    EXPECT_TRUE(SameBytes(SolveSof(plant, agree).K, r0.K)) << name;
  }
}

// Known optimum. dx = a x + w + u, z = [x; r u], y = x, u = k y (a < 0):
//   T(s) = [1; r k] / (s - a - k),  stable for k < -a, a first-order low-pass, so
//   ||T||_inf = |T(0)| = sqrt(1 + r^2 k^2) / (-a - k) =: g(k).
// d ln g / dk = r^2 k / (1 + r^2 k^2) + 1 / (-a - k) = 0  <=>  1 - a r^2 k = 0, so
//   k* = 1 / (a r^2),  and for a = -1: g(k*) = r / sqrt(1 + r^2)
// (g -> inf as k -> -a and g -> r as k -> -inf, so this is the global minimum). With r = 2:
//   k* = -1/4, ||T||* = 2 / sqrt(5).
TEST(SolveSof, FirstOrderPlantReachesTheAnalyticOptimum) {
  LftPlant p;
  p.name = "first_order";
  p.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  p.B1 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.B2 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.C1 = (Eigen::MatrixXd(2, 1) << 1.0, 0.0).finished();
  p.C2 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.D11 = Eigen::MatrixXd::Zero(2, 1);
  p.D12 = (Eigen::MatrixXd(2, 1) << 0.0, 2.0).finished();
  p.D21 = Eigen::MatrixXd::Zero(1, 1);
  const SofResult r = SolveSof(p, SofOptions{});
  ASSERT_TRUE(r.stable);
  EXPECT_NEAR(r.norm, 2.0 / std::sqrt(5.0), 1e-7);
  EXPECT_NEAR(r.K(0, 0), -0.25, 1e-3);  // the optimum is flat: |dK| ~ sqrt(dnorm)
}

// Changes the value of the first record of `kind` in the memo file at `path` by one ulp and
// makes its checksum match (the format of synth/goals/evaluation_memo.h): a record as a build
// whose arithmetic differs would have written it. False when there is no such record.
bool TamperFirstRecordOfKind(const std::string& path, char kind) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto read = [&bytes](std::size_t at, auto v) {
    std::memcpy(&v, bytes.data() + at, sizeof(v));
    return v;
  };
  std::size_t at = 16;  // "FTCMEMO1" and the fingerprint
  while (at < bytes.size()) {
    const std::size_t key_at = at + 4;
    const std::size_t count_at = key_at + read(at, std::uint32_t{});
    std::size_t end = count_at + 4;
    for (std::uint32_t k = 0; k < read(count_at, std::uint32_t{}); ++k) {
      end += 32 + 8 * static_cast<std::size_t>(read(end + 16, std::int64_t{}) *
                                               read(end + 24, std::int64_t{}));
    }
    if (bytes[key_at] == kind) {
      const std::size_t value_at = count_at + 4;
      const double v = std::nextafter(read(value_at, double{}), 1e300);
      std::memcpy(bytes.data() + value_at, &v, 8);
      const std::uint64_t checksum = goals::Fnv1a(bytes.data() + at, end - at);
      std::memcpy(bytes.data() + end, &checksum, 8);
      f.seekp(0);
      f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      return true;
    }
    at = end + 8;
  }
  return false;
}

// A checkpoint (SofOptions::checkpoint): a run that records its evaluations gives the bytes of a
// run without one; a second run on the file replays every evaluation and computes none; a run
// on a file cut partway through (a kill) replays the recorded part and computes the rest, with
// the same bytes again (K, norm, evaluation count), on another thread count too; another
// plant's file is refused. HE1 has 2 x 1 gains and restarts, AC2 6 x 3 random starts.
TEST(SolveSof, CheckpointResumesToTheBytesOfOneRun) {
  for (const char* name : {"HE1", "AC2"}) {
    const LftPlant plant = Plant(name);
    SofOptions options;
    options.threads = 2;
    // Every run with progress lines (the phase-1 line evaluates one more abscissa, a replay of
    // a key the run has): the same lookups in each.
    options.progress = [](const std::string&) {};
    const SofResult plain = SolveSof(plant, options);
    const std::string path = ::testing::TempDir() + "/sof_checkpoint_" + name + ".bin";
    std::remove(path.c_str());
    options.checkpoint = path;
    auto same = [&](const SofResult& r, const char* what) {
      EXPECT_TRUE(SameBytes(r.K, plain.K)) << name << " " << what;
      EXPECT_EQ(r.norm, plain.norm) << name << " " << what;
      EXPECT_EQ(r.evaluations, plain.evaluations) << name << " " << what;
      EXPECT_EQ(r.best_start, plain.best_start) << name << " " << what;
    };
    const SofResult first = SolveSof(plant, options);
    same(first, "recording");
    EXPECT_GT(first.computed, 20) << name;
    const SofResult replay = SolveSof(plant, options);
    same(replay, "replay");
    EXPECT_EQ(replay.computed, 0) << name;
    EXPECT_EQ(replay.replayed, first.computed + first.replayed) << name;
    // Killed partway: the file cut inside a record at about 40 % of its length, resumed on
    // another thread count.
    std::filesystem::resize_file(path, std::filesystem::file_size(path) * 2 / 5 + 3);
    SofOptions resume = options;
    resume.threads = 1;
    std::string lines;
    resume.progress = [&lines](const std::string& l) { lines += l + "\n"; };
    const SofResult resumed = SolveSof(plant, resume);
    EXPECT_NE(lines.find("bytes of a cut-short record dropped"), std::string::npos) << lines;
    same(resumed, "resumed");
    EXPECT_GT(resumed.replayed, 0) << name;
    EXPECT_GT(resumed.computed, 0) << name;
    EXPECT_EQ(resumed.replayed + resumed.computed, replay.replayed) << name;
    // A stale record of grid values with gradients (the epigraph's kind), the file's first one
    // of that kind, which a run checks whichever record its threads replay first: the run ends
    // with the memo's error.
    ASSERT_TRUE(TamperFirstRecordOfKind(path, 'P')) << name;
    EXPECT_THROW(SolveSof(plant, options), goals::EvaluationMemoError) << name;
    // The file is of this plant, not of another one (nor of this plant's order-1 augmentation).
    SofOptions other = options;
    other.order = 1;
    EXPECT_THROW(SolveSof(plant, other), goals::EvaluationMemoError) << name;
    EXPECT_THROW(SolveSof(Plant(std::string(name) == "HE1" ? "AC2" : "HE1"), options),
                 goals::EvaluationMemoError)
        << name;
    std::remove(path.c_str());
  }
}

// Order k: the static gain on the augmented plant is the k-th order controller on the plant.
TEST(SolveSof, OrderOneControllerClosesTheSameLoop) {
  const LftPlant plant = Plant("NN2");
  SofOptions options;
  options.order = 1;
  options.random_starts = 1;
  const SofResult r = SolveSof(plant, options);
  ASSERT_TRUE(r.stable);
  ASSERT_EQ(r.controller.nx(), 1);
  const lti::StateSpace loop =
      lti::LowerLft(plant.ToStateSpace(), r.controller, plant.ny(), plant.nu());
  EXPECT_NEAR(lti::HinfNorm(loop).norm, r.norm, 1e-9 * r.norm);
  // A first-order controller can do no worse than HIFOO's static one (2.2215833).
  EXPECT_LE(r.norm, 2.2215833 * 1.01);
}

// The grid of a small plant is 0, the log-spaced points and every |p|, sorted (as before the
// cap: every COMPleib plant has far fewer than kMaxGridPoles poles).
TEST(SofFrequencyGrid, EveryPoleMagnitudeOfASmallPlant) {
  const LftPlant plant = Plant("AC2");
  const std::vector<double> grid = SofFrequencyGrid(plant, 40);
  const Eigen::VectorXcd poles = lti::Poles(plant.A);
  std::vector<double> expected{0.0};
  double lo = 1e300, hi = 0.0;
  for (const auto& p : poles) {
    if (std::abs(p) > 0.0) {
      lo = std::min(lo, std::abs(p));
      hi = std::max(hi, std::abs(p));
      expected.push_back(std::abs(p));
    }
  }
  for (const double w : lti::LogSpace(0.01 * lo, 100.0 * hi, 40)) expected.push_back(w);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(grid, expected);
}

// A plant of 200 real poles (HeatPlant, synth/benchmark/heat_plant.h) gets at most
// kMaxGridPoles of them on the grid, and every |p| is within a factor 1.5 of a grid point.
TEST(SofFrequencyGrid, AtMostTheCapOfRepresentativePolesOfALargePlant) {
  const LftPlant plant = HeatPlant(200).ToDense();
  const std::vector<double> grid = SofFrequencyGrid(plant, 40);
  EXPECT_LE(grid.size(), 1u + 40u + static_cast<std::size_t>(kMaxGridPoles));
  EXPECT_EQ(grid.front(), 0.0);
  EXPECT_TRUE(std::is_sorted(grid.begin(), grid.end()));
  EXPECT_EQ(std::adjacent_find(grid.begin(), grid.end()), grid.end());  // no repeats
  const Eigen::VectorXcd poles = lti::Poles(plant.A);
  ASSERT_EQ(poles.size(), 200);
  for (const auto& p : poles) {
    bool near = false;
    for (const double w : grid)
      near = near || (w > 0.0 && std::abs(std::log(std::abs(p) / w)) <= std::log(1.5) + 1e-12);
    EXPECT_TRUE(near) << p;
  }
}

TEST(LftPlant, LoadsTheSixteenCompleibPlants) {
  const auto plants = LoadPlantsFile(kPlants);
  ASSERT_EQ(plants.size(), 16u);
  EXPECT_EQ(plants[1].name, "AC2");
  EXPECT_EQ(plants[1].nx(), 5);
  EXPECT_EQ(plants[1].ToStateSpace().nu(), plants[1].nw() + plants[1].nu());
}

const char* kGood = R"({"name": "P", "nx": 1, "nw": 1, "nu": 1, "nz": 1, "ny": 1,
  "A": [[-1]], "B1": [[1]], "B2": [[1]], "C1": [[1]], "C2": [[1]],
  "D11": [[0]], "D12": [[0]], "D21": [[0]]})";

std::string ErrorOf(const std::string& text) {
  try {
    LoadPlantsString(text, "plants.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LftPlant, RejectsBadFiles) {
  EXPECT_EQ(LoadPlantsString(std::string("[") + kGood + "]", "p.json").size(), 1u);
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return "[" + s + "]";
  };
  EXPECT_NE(ErrorOf(kGood).find("list"), std::string::npos);  // not a list
  EXPECT_NE(ErrorOf("[]").find("no plant"), std::string::npos);
  EXPECT_NE(ErrorOf(replace(kGood, "\"A\": [[-1]], ", "")).find("A"), std::string::npos);
  EXPECT_NE(ErrorOf(replace(kGood, "[[-1]]", "[[-1, 0]]")).find("A must be 1 x 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace(kGood, "\"nx\": 1", "\"nx\": 0")).find("nx"), std::string::npos);
  EXPECT_NE(ErrorOf(replace(kGood, "\"B2\": [[1]]", "\"B2\": [[\"x\"]]")).find("B2"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(replace(kGood, "\"name\": \"P\"", "\"name\": \"P\", \"D22\": [[0]]")).find("D22"),
      std::string::npos);
  EXPECT_NE(ErrorOf(std::string("[") + kGood + "," + kGood + "]").find("duplicate"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[{").find("plants.json"), std::string::npos);  // not JSON
  EXPECT_THROW(LoadPlantsFile("/nonexistent/plants.json"), io::InputError);
}

}  // namespace
}  // namespace ftc::benchmark
