// The sparse SOF solver (synth/benchmark/sparse_sof.h) on small synthetic sparse plants,
// against the dense path: eigenvalues by lti::Poles of the summed matrix, the norm by the dense
// SolveSof.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string>

#include "synth/benchmark/heat_plant.h"
#include "synth/benchmark/sof.h"
#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/benchmark/sparse_sof.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/poles.h"

namespace ftc::benchmark {
namespace {

double DenseAbscissa(const SparseLftPlant& p, const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd Acl =
      Eigen::MatrixXd(p.A) + Eigen::MatrixXd(p.B2) * K * Eigen::MatrixXd(p.C2);
  return lti::Poles(Acl).real().maxCoeff();
}

TEST(SparseSof, HeatPlantStabilisedAndWithinOnePercentOfTheDensePath) {
  const SparseLftPlant p = HeatPlant(30);
  ASSERT_GT(DenseAbscissa(p, Eigen::MatrixXd::Zero(2, 2)), 0.1);  // unstable open loop
  SparseSofOptions so;
  so.random_starts = 1;
  so.threads = 1;
  const SparseSofResult s = SolveSparseSof(p, so);
  ASSERT_TRUE(s.stable);
  EXPECT_TRUE(s.certified);  // 30 states: the dense certificate ran
  EXPECT_LT(DenseAbscissa(p, s.K), 0.0);
  EXPECT_NEAR(s.abscissa_eigenvalue.real(), DenseAbscissa(p, s.K), 1e-8);
  // The reported norm is the dense exact norm of the returned loop.
  const lti::HinfNormResult h = lti::HinfNorm(p.ToDense().CloseLoop(s.K));
  EXPECT_NEAR(s.norm, h.norm, 1e-6 * h.norm);
  SofOptions d;
  d.random_starts = 1;
  d.threads = 1;
  const SofResult r = SolveSof(p.ToDense(), d);
  ASSERT_TRUE(r.stable);
  EXPECT_LE(s.norm, 1.01 * r.norm) << "sparse " << s.norm << ", dense " << r.norm;
}

TEST(SparseSof, FarUnstablePairIsCountedAndStabilised) {
  // The heat stencil with an unstable oscillator 0.5 +- 60j (synth/benchmark/heat_plant.h): the six
  // eigenvalues nearest 0 are all of the stencil, so Arnoldi near 0 or near a real shift does
  // not see the pair. The open-loop count must be 3 (dense eigenvalues: the stencil's +0.199
  // and the pair), and the returned gain must stabilise all of them by dense eigenvalues,
  // the reported abscissa being the dense one (1e-8).
  const SparseLftPlant p = HeatPlantWithOscillator(30, 0.5, 60.0);
  const Eigen::VectorXcd open = lti::Poles(Eigen::MatrixXd(p.A));
  ASSERT_EQ((open.real().array() > 0.0).count(), 3);
  SparseSofOptions so;
  so.random_starts = 1;
  so.threads = 1;
  so.deep.outer_rounds = 1;
  const SparseSofResult s = SolveSparseSof(p, so);
  EXPECT_EQ(s.open_loop_unstable, 3);
  EXPECT_NEAR(s.open_loop_abscissa, 0.5, 1e-8);
  ASSERT_TRUE(s.stable);
  EXPECT_EQ(s.closed_loop_unstable, 0);
  EXPECT_LT(DenseAbscissa(p, s.K), 0.0);
  EXPECT_NEAR(s.abscissa_eigenvalue.real(), DenseAbscissa(p, s.K), 1e-8);
  const lti::HinfNormResult h = lti::HinfNorm(p.ToDense().CloseLoop(s.K));
  EXPECT_NEAR(s.norm, h.norm, 1e-6 * h.norm);
}

// Phase 1's fallback on dense eigenvalues (sparse_sof.h, "phase 1"): a stable oscillator
// -0.05 +- 60j that the negative K_00 asked for by the stencil's unstable eigenvalue drives
// unstable (heat_plant.h, drive -1). With one tracked shift (max_tracked_shifts = 1, so the scan
// can add none) Arnoldi near the real shift never sees the pair: the tracked phase 1 ends with
// a K that is not stable, and without the fallback (dense_stabilise_max_states = 0) so does the
// run, while the argument principle counts the unstable eigenvalues that dense eigenvalues
// show. With the fallback, the same run ends stable by dense eigenvalues, its reported abscissa
// the dense one (1e-8) and its norm the dense exact norm (1e-6); with a time limit that has
// passed, the fallback stops and the run says so.
TEST(SparseSof, DenseFallbackStabilisesWhatTheTrackedShiftsCannotSee) {
  const SparseLftPlant p = HeatPlantWithOscillator(30, -0.05, 60.0, -1.0);
  const Eigen::VectorXcd open = lti::Poles(Eigen::MatrixXd(p.A));
  ASSERT_EQ((open.real().array() > 0.0).count(), 1);  // the stencil's +0.199 only
  SparseSofOptions so;
  so.random_starts = 1;
  so.threads = 1;
  so.max_tracked_shifts = 1;
  so.deep.outer_rounds = 1;
  std::string lines;
  so.progress = [&lines](const std::string& l) { lines += l + "\n"; };
  SparseSofOptions blind = so;
  blind.dense_stabilise_max_states = 0;
  const SparseSofResult b = SolveSparseSof(p, blind);
  EXPECT_EQ(b.open_loop_unstable, 1);
  EXPECT_FALSE(b.stable);
  // The argument principle counts the unstable pair near the open loop's resonance at 60
  // (sparse_sof.h, "stable": the samples around lightly damped eigenvalues of A).
  const Eigen::VectorXcd closed =
      lti::Poles(Eigen::MatrixXd(p.A) + Eigen::MatrixXd(p.B2) * b.K * Eigen::MatrixXd(p.C2));
  EXPECT_EQ(b.closed_loop_unstable, (closed.real().array() > 0.0).count()) << closed;
  EXPECT_EQ(lines.find("dense eigenvalues"), std::string::npos) << lines;
  lines.clear();
  const SparseSofResult s = SolveSparseSof(p, so);
  ASSERT_TRUE(s.stable) << lines;
  EXPECT_NE(lines.find("phase 1 again on the dense eigenvalues (32 states)"), std::string::npos)
      << lines;
  EXPECT_EQ(s.closed_loop_unstable, 0);
  EXPECT_LT(DenseAbscissa(p, s.K), 0.0);
  EXPECT_NEAR(s.abscissa_eigenvalue.real(), DenseAbscissa(p, s.K), 1e-8);
  const lti::HinfNormResult h = lti::HinfNorm(p.ToDense().CloseLoop(s.K));
  EXPECT_NEAR(s.norm, h.norm, 1e-6 * h.norm);
  // The fallback stops at the time limit (here passed before it starts): the run reports it.
  SparseSofOptions late = so;
  late.time_limit_seconds = 1e-9;
  lines.clear();
  const SparseSofResult t = SolveSparseSof(p, late);
  EXPECT_FALSE(t.stable);
  EXPECT_TRUE(t.time_limit_reached);
  EXPECT_NE(lines.find("reached in phase 1 on the dense eigenvalues"), std::string::npos) << lines;
}

// Where the fallback ends unstable as well, the start keeps the lower dense abscissa of the
// tracked phase 1's gain and the fallback's (sparse_sof.h, "phase 1"). The plant cannot be
// stabilised: an oscillator 0.1 +- 60j that no actuator drives (drive 0) beside the stencil's
// +0.199. The tracked phase 1 moves the stencil's eigenvalue left, to a gain whose dense
// abscissa is the oscillator's 0.1; the fallback, stopped by a limit already past, stays at its
// start K = 0 (abscissa 0.199). The kept gain is the tracked one, to the bit of the run without
// the fallback, and the reported abscissa is its dense one (1e-8).
TEST(SparseSof, AnUnstableFallbackKeepsTheLowerAbscissa) {
  const SparseLftPlant p = HeatPlantWithOscillator(30, 0.1, 60.0, 0.0);
  SparseSofOptions so;
  so.random_starts = 0;
  so.threads = 1;
  so.time_limit_seconds = 1e-9;
  std::string lines;
  so.progress = [&lines](const std::string& l) { lines += l + "\n"; };
  SparseSofOptions blind = so;
  blind.dense_stabilise_max_states = 0;
  const SparseSofResult b = SolveSparseSof(p, blind);
  EXPECT_FALSE(b.stable);
  lines.clear();
  const SparseSofResult t = SolveSparseSof(p, so);
  EXPECT_FALSE(t.stable);
  EXPECT_TRUE(t.time_limit_reached);
  EXPECT_NE(lines.find("; kept the tracked result (dense abscissa"), std::string::npos) << lines;
  ASSERT_EQ(t.K.size(), b.K.size());
  EXPECT_EQ(std::memcmp(t.K.data(), b.K.data(), sizeof(double) * b.K.size()), 0) << t.K;
  EXPECT_NEAR(DenseAbscissa(p, t.K), 0.1, 1e-6);  // the undriven pair, which no gain moves
  EXPECT_GT(DenseAbscissa(p, Eigen::MatrixXd::Zero(2, 2)), 0.19);
  EXPECT_NEAR(t.abscissa_eigenvalue.real(), DenseAbscissa(p, t.K), 1e-8);
}

// The final norm samples the closed loop's lightly damped poles that the scan at K sees
// (sparse_sof.h, "result"): a stable oscillator -1e-4 +- 60j in w and z that no actuator drives
// (drive 0, so no gain moves it), whose peak (about 1 / 2e-4 = 5000, width about 1e-4) the log
// grid steps over. Without the dense certificate (certify_max_states = 0) and without the
// refinement of the grid's local maxima (refine_peaks = 0, which would find this lone peak
// from its tails; the lti tests have one that it misses), the sampled value of the returned
// loop is the dense exact norm (1e-6), still a lower bound.
TEST(SparseSof, FinalNormSamplesTheLightlyDampedPolesThatTheScanSees) {
  const SparseLftPlant p = HeatPlantWithOscillator(30, -1e-4, 60.0, 0.0);
  SparseSofOptions so;
  so.random_starts = 0;
  so.threads = 1;
  so.deep.outer_rounds = 1;
  so.final_norm.certify_max_states = 0;
  so.final_norm.refine_peaks = 0;
  const SparseSofResult s = SolveSparseSof(p, so);
  ASSERT_TRUE(s.stable);
  EXPECT_FALSE(s.certified);
  EXPECT_LT(DenseAbscissa(p, s.K), 0.0);
  const lti::HinfNormResult h = lti::HinfNorm(p.ToDense().CloseLoop(s.K));
  ASSERT_GT(h.norm, 1000.0);  // the oscillator's peak is the norm
  EXPECT_NEAR(h.peak_frequency, 60.0, 0.5);
  EXPECT_NEAR(s.norm, h.norm, 1e-6 * h.norm);
  EXPECT_LE(s.norm, h.norm * (1.0 + 1e-9));
}

TEST(SparseSof, EveryStartEndsStableByDenseEigenvalues) {
  // Property: from several seeds (random starts of scale 3, most of them unstable), the
  // returned gain's closed loop is stable by a dense eigenvalue computation.
  const SparseLftPlant p = HeatPlant(30);
  for (std::uint64_t seed : {2u, 3u, 4u}) {
    SparseSofOptions so;
    so.random_starts = 1;
    so.start_scale = 3.0;
    so.seed = seed;
    so.threads = 1;
    so.deep.outer_rounds = 1;
    const SparseSofResult s = SolveSparseSof(p, so);
    ASSERT_TRUE(s.stable) << seed;
    EXPECT_LT(DenseAbscissa(p, s.K), 0.0) << seed;
    EXPECT_EQ(s.closed_loop_unstable, 0) << seed;
  }
}

TEST(SparseSof, SameBytesTwiceAndForAnyThreadCount) {
  const SparseLftPlant p = HeatPlant(30);
  SparseSofOptions so;
  so.random_starts = 1;
  so.deep.outer_rounds = 1;
  so.threads = 1;
  const SparseSofResult a = SolveSparseSof(p, so);
  so.threads = 2;
  const SparseSofResult b = SolveSparseSof(p, so);
  ASSERT_EQ(a.K.size(), b.K.size());
  EXPECT_EQ(std::memcmp(a.K.data(), b.K.data(), sizeof(double) * a.K.size()), 0);
  EXPECT_EQ(a.norm, b.norm);
  EXPECT_EQ(a.best_start, b.best_start);
}

TEST(SparseSof, PlantsAboveDeepMaxStatesGetTheShallowSearch) {
  // The depth is chosen by the plant's size alone. A 30-state plant with deep_max_states = 29
  // runs `shallow` (a); with deep_max_states = 30 it runs `deep` (b, where the two members are
  // swapped, so b gives a's bytes only if it took `deep`); the default deep search (c) differs.
  const SparseLftPlant p = HeatPlant(30);
  SparseSofOptions a;
  a.random_starts = 0;
  a.threads = 1;
  a.deep_max_states = 29;
  SparseSofOptions b = a;
  b.deep_max_states = 30;
  b.deep = a.shallow;
  b.shallow = a.deep;
  SparseSofOptions c = a;
  c.deep_max_states = 30;
  const SparseSofResult ra = SolveSparseSof(p, a);
  const SparseSofResult rb = SolveSparseSof(p, b);
  const SparseSofResult rc = SolveSparseSof(p, c);
  ASSERT_TRUE(ra.stable);
  ASSERT_TRUE(rc.stable);
  ASSERT_EQ(ra.K.size(), rb.K.size());
  EXPECT_EQ(std::memcmp(ra.K.data(), rb.K.data(), sizeof(double) * ra.K.size()), 0);
  EXPECT_EQ(ra.evaluations, rb.evaluations);
  EXPECT_NE(ra.evaluations, rc.evaluations);
}

TEST(SparseSof, SecondPassKeepsTheLowerSweepOfBoth) {
  // The second pass (SparseSearchDepth::passes) reruns the rounds from the phase-1 gain on the
  // grown Omega and keeps the lower sweep of the two passes: its objective is at most that of
  // one pass, which it contains (its first pass is the same run, so it costs more evaluations).
  const SparseLftPlant p = HeatPlant(30);
  SparseSofOptions two;
  two.random_starts = 0;
  two.threads = 1;
  ASSERT_EQ(two.deep.passes, 2);
  SparseSofOptions one = two;
  one.deep.passes = 1;
  std::string lines1, lines2;
  one.progress = [&](const std::string& l) { lines1 += l + "\n"; };
  two.progress = [&](const std::string& l) { lines2 += l + "\n"; };
  const SparseSofResult r1 = SolveSparseSof(p, one);
  const SparseSofResult r2 = SolveSparseSof(p, two);
  ASSERT_TRUE(r1.stable);
  ASSERT_TRUE(r2.stable);
  EXPECT_LE(r2.objective, r1.objective);
  EXPECT_GT(r2.evaluations, r1.evaluations);
  EXPECT_EQ(lines1.find("pass 2 round 0:"), std::string::npos) << lines1;
  EXPECT_NE(lines2.find("start 0: pass 2 round 0:"), std::string::npos) << lines2;
  // The first pass is the one-pass run: its lines (up to "done" there, up to the second pass
  // here) are the same but for the wall seconds that each line ends with.
  const auto without_seconds = [](const std::string& text) {
    return std::regex_replace(text, std::regex("[,;] [0-9]+\\.[0-9] s"), "");
  };
  const std::size_t end1 = lines1.find("start 0: done");
  const std::size_t end2 = lines2.find("start 0: pass 2 round 0:");
  ASSERT_NE(end1, std::string::npos) << lines1;
  ASSERT_NE(end2, std::string::npos) << lines2;
  EXPECT_EQ(without_seconds(lines2.substr(0, end2)), without_seconds(lines1.substr(0, end1)));
  EXPECT_LT(DenseAbscissa(p, r2.K), 0.0);
}

TEST(SparseSof, TimeLimitStopsPhaseTwoAndKeepsTheStabilisingGain) {
  // A limit already past when phase 2 starts (1 ns): every start that phase 1 stabilises
  // keeps its phase-1 gain and its first sweep, the result is still stable (dense
  // eigenvalues) with a certified norm, and no lower than the norm the rounds reach without
  // the limit. A limit not reached (1e6 s, and inf) gives the bytes of the default run.
  const SparseLftPlant p = HeatPlant(30);
  SparseSofOptions base;
  base.random_starts = 1;
  base.threads = 1;
  base.deep.outer_rounds = 2;  // three rounds in one pass: 11.08 -> 5.03 on this plant
  base.deep.passes = 1;
  SparseSofOptions tight = base;
  tight.time_limit_seconds = 1e-9;
  std::string lines;
  tight.progress = [&](const std::string& l) { lines += l + "\n"; };
  const SparseSofResult t = SolveSparseSof(p, tight);
  EXPECT_TRUE(t.time_limit_reached);
  // Start 0 stops before its first round, and no round runs. Start 1 (one thread: after
  // start 0) stops in phase 1, since start 0 is stable (sparse_sof.h, "time").
  for (const char* start :
       {"start 0: time limit of 1e-09 s reached before round 0",
        "start 1: time limit of 1e-09 s reached in phase 1, and another start is stable"}) {
    EXPECT_NE(lines.find(start), std::string::npos) << lines;
  }
  EXPECT_EQ(lines.find(": round "), std::string::npos) << lines;
  // Start 1 stops without the fallback on dense eigenvalues.
  EXPECT_EQ(lines.find("phase 1 again on the dense eigenvalues"), std::string::npos) << lines;
  ASSERT_TRUE(t.stable);
  EXPECT_LT(DenseAbscissa(p, t.K), 0.0);
  EXPECT_TRUE(t.certified);
  const lti::HinfNormResult h = lti::HinfNorm(p.ToDense().CloseLoop(t.K));
  EXPECT_NEAR(t.norm, h.norm, 1e-6 * h.norm);

  const SparseSofResult d = SolveSparseSof(p, base);
  EXPECT_FALSE(d.time_limit_reached);
  ASSERT_TRUE(d.stable);
  EXPECT_LT(d.norm, t.norm);
  EXPECT_GT(d.evaluations, t.evaluations);  // the rounds ran
  for (double limit : {1e6, std::numeric_limits<double>::infinity()}) {
    SparseSofOptions loose = base;
    loose.time_limit_seconds = limit;
    const SparseSofResult l = SolveSparseSof(p, loose);
    EXPECT_FALSE(l.time_limit_reached) << limit;
    ASSERT_EQ(l.K.size(), d.K.size());
    EXPECT_EQ(std::memcmp(l.K.data(), d.K.data(), sizeof(double) * d.K.size()), 0) << limit;
    EXPECT_EQ(l.evaluations, d.evaluations) << limit;
  }
  SparseSofOptions bad = base;
  for (double limit : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    bad.time_limit_seconds = limit;
    EXPECT_THROW(SolveSparseSof(p, bad), std::invalid_argument) << limit;
  }
}

// The default number of starts is the depth's (sparse_sof.h, "starts"): K = 0 and 4 random
// starts up to deep_max_states, K = 0 and 1 above; an explicit random_starts overrides both.
// With a limit already past when phase 2 starts and one thread, each start's outcome (its
// phase-1 gain and first sweep, or its stop in phase 1 once an earlier start is stable) does
// not depend on how many starts follow (the start points are drawn in order), so the choice
// over five starts is no higher than over the first two of them.
TEST(SparseSof, TheDepthSetsTheDefaultNumberOfStarts) {
  const SparseLftPlant p = HeatPlant(30);
  auto run = [&](int random_starts, int deep_max_states, std::string* lines) {
    SparseSofOptions o;
    o.random_starts = random_starts;
    o.deep_max_states = deep_max_states;
    o.threads = 1;
    o.time_limit_seconds = 1e-9;
    o.progress = [lines](const std::string& l) { *lines += l + "\n"; };
    return SolveSparseSof(p, o);
  };
  auto starts_run = [](const std::string& lines) {
    int k = 0;
    while (lines.find("start " + std::to_string(k) + ": time limit") != std::string::npos) ++k;
    return k;
  };
  std::string deep, shallow, two, four_shallow;
  const SparseSofResult d = run(-1, 600, &deep);
  EXPECT_EQ(starts_run(deep), 5) << deep;
  EXPECT_NE(deep.find("deep search: 5 starts"), std::string::npos) << deep;
  run(-1, 0, &shallow);
  EXPECT_EQ(starts_run(shallow), 2) << shallow;
  EXPECT_NE(shallow.find("shallow search: 2 starts"), std::string::npos) << shallow;
  const SparseSofResult t = run(1, 600, &two);
  EXPECT_EQ(starts_run(two), 2) << two;
  run(3, 0, &four_shallow);
  EXPECT_EQ(starts_run(four_shallow), 4) << four_shallow;
  ASSERT_TRUE(d.stable);
  ASSERT_TRUE(t.stable);
  EXPECT_LE(d.objective, t.objective);
}

// The limit inside a round, made deterministic by a clock that ticks one second per reading
// (SparseSofOptions::clock): reading 1 is the call's start, reading 2 the check before round 0,
// then one reading before each BFGS iteration of the round. A limit of 2 s stops round 0's BFGS
// before its first iteration: the round did not move, so it is neither stepped nor swept again.
// A limit of 3 s lets one iteration run: the round skips its epigraph step, sweeps the moved
// point and keeps it where that sweep is lower. Both end stable and certified, the same bytes
// on every run.
TEST(SparseSof, ATickingClockStopsARoundInsideItsBfgs) {
  const SparseLftPlant p = HeatPlant(30);
  auto run = [&](double limit, std::string* lines) {
    SparseSofOptions o;
    o.random_starts = 0;
    o.threads = 1;
    o.deep.outer_rounds = 2;
    o.deep.passes = 1;
    o.time_limit_seconds = limit;
    auto ticks = std::make_shared<double>(0.0);
    o.clock = [ticks] { return *ticks += 1.0; };
    o.progress = [lines](const std::string& l) {
      if (lines != nullptr) *lines += l + "\n";
    };
    return SolveSparseSof(p, o);
  };
  std::string unmoved, moved;
  const SparseSofResult a = run(2.0, &unmoved);
  EXPECT_TRUE(a.time_limit_reached);
  EXPECT_NE(unmoved.find("start 0: time limit of 2 s reached in round 0"), std::string::npos)
      << unmoved;
  EXPECT_EQ(unmoved.find(": round 0:"), std::string::npos) << unmoved;  // no step, no sweep
  const SparseSofResult b = run(3.0, &moved);
  EXPECT_TRUE(b.time_limit_reached);
  const std::size_t round = moved.find("start 0: round 0:");
  ASSERT_NE(round, std::string::npos) << moved;
  const std::string line = moved.substr(round, moved.find('\n', round) - round);
  EXPECT_NE(line.find("1 iterations, stopped"), std::string::npos) << line;
  EXPECT_NE(line.find("skipped: time limit"), std::string::npos) << line;
  EXPECT_NE(moved.find("start 0: time limit of 3 s reached in round 0"), std::string::npos)
      << moved;
  EXPECT_EQ(moved.find(": round 1:"), std::string::npos) << moved;
  EXPECT_GT(b.evaluations, a.evaluations);
  for (const SparseSofResult* r : {&a, &b}) {
    ASSERT_TRUE(r->stable);
    EXPECT_TRUE(r->certified);
    EXPECT_LT(DenseAbscissa(p, r->K), 0.0);
  }
  EXPECT_LE(b.norm, a.norm * (1.0 + 1e-9));  // the moved point is kept only when it is lower
  const SparseSofResult again = run(3.0, nullptr);
  ASSERT_EQ(again.K.size(), b.K.size());
  EXPECT_EQ(std::memcmp(again.K.data(), b.K.data(), sizeof(double) * b.K.size()), 0);
  EXPECT_EQ(again.evaluations, b.evaluations);
}

}  // namespace
}  // namespace ftc::benchmark
