// BFGS for nonsmooth functions (synth/tuner/nonsmooth_bfgs.h): the progress-window stop and
// the caller's stop predicate.
#include "synth/tuner/nonsmooth_bfgs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace ftc::tuner {
namespace {

// f(x) = 1 + exp(-x_0) + (x_1 - 1)^2: smooth and convex, with infimum 1 approached only as
// x_0 -> infinity, so BFGS keeps making ever smaller relative progress.
ValueAt Creeping(const Eigen::VectorXd& x) {
  ValueAt v{1.0 + std::exp(-x[0]) + (x[1] - 1.0) * (x[1] - 1.0), Eigen::VectorXd(2)};
  v.gradient << -std::exp(-x[0]), 2.0 * (x[1] - 1.0);
  return v;
}

const Eigen::VectorXd kStart = (Eigen::VectorXd(2) << 0.0, 3.0).finished();
constexpr int kMaxIterations = 200;

// The value after k iterations without the window (the values never increase, so the best
// point seen is the last iterate).
double ValueAfter(int k) { return Bfgs(Creeping, kStart, 0.0, k).value; }

TEST(NonsmoothBfgs, WindowOffIsTheDefault) {
  const BfgsResult a = Bfgs(Creeping, kStart, 0.0, kMaxIterations, 0.0, 0);
  const BfgsResult b = Bfgs(Creeping, kStart, 0.0, kMaxIterations, 0.0, 0,
                            std::numeric_limits<double>::infinity(), 0, BfgsWindow{});
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.evaluations, b.evaluations);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), sizeof(double) * 2), 0);  // bitwise
}

TEST(NonsmoothBfgs, WindowStopsAtTheFirstIterationWithoutProgress) {
  constexpr int kWindow = 5;
  constexpr double kProgress = 1e-3;
  const BfgsResult r = Bfgs(Creeping, kStart, 0.0, kMaxIterations, 0.0, 0,
                            std::numeric_limits<double>::infinity(), 0, {kWindow, kProgress});
  EXPECT_STREQ(r.reason, "no progress over the window");
  const int k = r.iterations;
  ASSERT_GT(k, kWindow);
  ASSERT_LT(k, kMaxIterations);
  // The stopping iterate is the one the run without the window reaches after k iterations.
  EXPECT_EQ(r.value, ValueAfter(k));
  // The rule holds at k and not at k - 1.
  EXPECT_GT(ValueAfter(k), (1.0 - kProgress) * ValueAfter(k - kWindow));
  EXPECT_LE(ValueAfter(k - 1), (1.0 - kProgress) * ValueAfter(k - 1 - kWindow));
  // It stopped near the infimum 1: the last window gained at most 0.1 %.
  EXPECT_LT(r.value, 1.0 + 0.05);
}

// A stop predicate that turns true after k calls stops the run before iteration k + 1: the same
// iterate, bit for bit, as the run of k iterations, with the reason "stopped".
TEST(NonsmoothBfgs, StopPredicateEndsTheRunBeforeTheNextIteration) {
  constexpr int kIterations = 7;
  int calls = 0;
  const BfgsResult r =
      Bfgs(Creeping, kStart, 0.0, kMaxIterations, 0.0, 0, std::numeric_limits<double>::infinity(),
           0, BfgsWindow{}, [&] { return ++calls > kIterations; });
  EXPECT_STREQ(r.reason, "stopped");
  EXPECT_EQ(r.iterations, kIterations);
  EXPECT_EQ(calls, kIterations + 1);
  const BfgsResult k = Bfgs(Creeping, kStart, 0.0, kIterations);
  EXPECT_EQ(r.evaluations, k.evaluations);
  ASSERT_EQ(r.x.size(), 2);
  EXPECT_EQ(std::memcmp(r.x.data(), k.x.data(), sizeof(double) * 2), 0);  // bitwise
  // Stopped at once: the start point, one evaluation.
  const BfgsResult none =
      Bfgs(Creeping, kStart, 0.0, kMaxIterations, 0.0, 0, std::numeric_limits<double>::infinity(),
           0, BfgsWindow{}, [] { return true; });
  EXPECT_STREQ(none.reason, "stopped");
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(none.evaluations, 1);
  EXPECT_EQ(none.value, Creeping(kStart).value);
}

}  // namespace
}  // namespace ftc::tuner
