// The general tuner on problems with known optima, its gradients, and its determinism.
#include "synth/tuner/tuner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "synth/lti/frequency_response.h"
#include "synth/tuner/epigraph.h"
#include "synth/tuner/inner_solver.h"
#include "tests/testing/integrator_loop.h"

namespace ftc::tuner {
namespace {

constexpr double kOptimumTol = 1e-6;   // certified optimum vs closed form, relative
constexpr double kJacobianTol = 1e-6;  // analytic vs central differences, relative

// Two competing goals on the integrator loop (u = k (r - y)):
//   f1 = || d -> y ||_inf = || 1/(s+k) || = 1/k            (wants k large)
//   f2 = c || r -> u ||_inf = c || k s/(s+k) || = c k      (wants k small, sup at w -> inf)
// max(f1, f2) is minimised at k* = 1/sqrt(c) with value sqrt(c).
TuningProblem CompetingGoals(double c) {
  const lti::Interconnection model = testing::IntegratorLoop();
  goals::Requirement g1;
  g1.id = "d->y";
  g1.type = goals::GoalType::kGain;
  g1.from = {"d"};
  g1.to = {"y"};
  goals::Requirement g2 = g1;
  g2.id = "r->u";
  g2.from = {"r"};
  g2.to = {"u"};
  g2.weight = lti::StateSpace::Gain(Eigen::MatrixXd::Constant(1, 1, c));
  const std::vector<double> grid = lti::LogSpace(1e-2, 1e3, 40);
  TuningPoint point;
  point.goals.emplace_back(g1, model, testing::kIntegratorLoopPorts, grid);
  point.goals.emplace_back(g2, model, testing::kIntegratorLoopPorts, grid);
  point.gain.K0 = Eigen::MatrixXd::Zero(1, 1);
  point.gain.terms.push_back({0, 0, 0, 1.0});  // K = x
  point.stability_plant =
      goals::GoalPlant{model.IoTransfer(testing::kIntegratorLoopPorts.controls,
                                        testing::kIntegratorLoopPorts.measurements),
                       0, 0};
  TuningProblem p;
  p.num_params = 1;
  p.initial = Eigen::VectorXd::Constant(1, 0.5);
  p.lower = Eigen::VectorXd::Constant(1, 1e-3);
  p.upper = Eigen::VectorXd::Constant(1, 1e3);
  p.start_scale = Eigen::VectorXd::Constant(1, 1.0);
  p.points.push_back(std::move(point));
  return p;
}

TEST(Tuner, FindsTheKnownOptimumOfTwoCompetingGoals) {
  for (double c : {0.25, 0.04}) {
    TunerOptions o;
    o.random_starts = 2;
    o.threads = 1;
    // Refine until grid and certified values agree to 1e-9 (the default 1e-4 would stop with
    // the w -> inf peak of r -> u approximated by the grid's last point, about 2e-6 low).
    o.grid_tolerance = 1e-9;
    const TunerResult r = Tune(CompetingGoals(c), o);
    EXPECT_TRUE(r.feasible);
    EXPECT_NEAR(r.x[0], 1.0 / std::sqrt(c), kOptimumTol * 10 / std::sqrt(c)) << c;
    EXPECT_NEAR(r.certified.worst_soft, std::sqrt(c), kOptimumTol * std::sqrt(c)) << c;
    // The certified values are the exact norms at the optimum: both goals active.
    EXPECT_NEAR(r.certified.values[0][0], std::sqrt(c), kOptimumTol * std::sqrt(c));
    EXPECT_NEAR(r.certified.values[0][1], std::sqrt(c), kOptimumTol * std::sqrt(c));
  }
}

// CompetingGoals(c) plus a second model whose gain is fixed at k = 1 (no parameter reaches it):
// its goal ||d -> y|| = 1/k = 1 pins the min-max value at 1, so any x in [1, 1/c] is a min-max
// optimum. The lexicographic stages must then drive the movable model to its own optimum
// k = 1/sqrt(c), value sqrt(c), and keep the pinned value.
TuningProblem PinnedPlusCompeting(double c) {
  TuningProblem p = CompetingGoals(c);
  TuningPoint pinned = p.points[0];
  pinned.goals.erase(pinned.goals.begin() + 1);  // d -> y only
  pinned.gain.K0 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  pinned.gain.terms.clear();
  pinned.label = 1.0;
  p.points.insert(p.points.begin(), std::move(pinned));
  return p;
}

TEST(Tuner, LexicographicStagesDriveTheMovableGoalsBelowAPinnedWorst) {
  const double c = 0.04;
  TunerOptions o;
  o.random_starts = 0;
  o.threads = 1;
  o.grid_tolerance = 1e-9;
  o.lexicographic_stages = 0;
  const TunerResult plain = Tune(PinnedPlusCompeting(c), o);
  EXPECT_NEAR(plain.certified.worst_soft, 1.0, 1e-9);
  ASSERT_EQ(plain.stages.size(), 1u);
  // Plain min-max stops as soon as the movable goals are below the pinned 1.
  EXPECT_GT(std::max(plain.certified.values[1][0], plain.certified.values[1][1]), 0.5);

  o.lexicographic_stages = 2;
  const TunerResult lex = Tune(PinnedPlusCompeting(c), o);
  EXPECT_TRUE(lex.feasible);
  EXPECT_NEAR(lex.certified.worst_soft, 1.0, 1e-9);     // the pinned worst is kept
  EXPECT_NEAR(lex.certified.values[0][0], 1.0, 1e-12);  // ... and it cannot move
  EXPECT_NEAR(lex.x[0], 1.0 / std::sqrt(c), kOptimumTol * 10 / std::sqrt(c));
  EXPECT_NEAR(lex.certified.values[1][0], std::sqrt(c), kOptimumTol * std::sqrt(c));
  EXPECT_NEAR(lex.certified.values[1][1], std::sqrt(c), kOptimumTol * std::sqrt(c));
  EXPECT_NEAR(lex.certified.worst_free, std::sqrt(c), kOptimumTol * std::sqrt(c));
  ASSERT_GE(lex.stages.size(), 2u);
  EXPECT_EQ(lex.stages[1].held, 1);  // the pinned model's goal
  EXPECT_TRUE(lex.stages[1].accepted);
  EXPECT_NEAR(lex.stages[1].worst_free, std::sqrt(c), kOptimumTol * std::sqrt(c));
  // Stage 3 holds both equalised goals of the movable model: nothing is left free.
  EXPECT_EQ(lex.stages.size(), 2u);
}

TEST(Tuner, LexicographicStagesLeaveAnEqualisedOptimumAlone) {
  // One model, both goals active at the min-max optimum: both are held, nothing is free, the
  // result is stage 1's.
  TunerOptions o;
  o.random_starts = 1;
  o.threads = 1;
  const TunerResult r = Tune(CompetingGoals(0.25), o);
  EXPECT_EQ(r.stages.size(), 1u);
  EXPECT_NEAR(r.certified.worst_soft, 0.5, 1e-4);
}

TEST(Tuner, HardGoalIsRespected) {
  // Make f2 hard with c = 0.25: f2 = 0.25 k <= 1 allows k <= 4, and f1 = 1/k is the only
  // soft goal: the optimum is k = 4, f1 = 0.25, on the hard constraint.
  TuningProblem p = CompetingGoals(0.25);
  goals::Requirement hard = p.points[0].goals[1].requirement();
  hard.hard = true;
  const lti::Interconnection model = testing::IntegratorLoop();
  p.points[0].goals[1] =
      goals::Goal(hard, model, testing::kIntegratorLoopPorts, lti::LogSpace(1e-2, 1e3, 40));
  TunerOptions o;
  o.random_starts = 1;
  const TunerResult r = Tune(p, o);
  EXPECT_TRUE(r.feasible);
  EXPECT_LE(r.certified.worst_hard, 1.0 + 1e-9);
  // With the default grid tolerance (1e-4) the optimum is found to that relative accuracy,
  // from the feasible side of the hard constraint.
  EXPECT_NEAR(r.x[0], 4.0, 4.0 * o.grid_tolerance);
  EXPECT_NEAR(r.certified.worst_soft, 0.25, 0.25 * o.grid_tolerance);
}

TEST(Tuner, EpigraphJacobianMatchesFiniteDifferences) {
  const TuningProblem p = CompetingGoals(0.25);
  const Epigraph e(p);
  Eigen::VectorXd z(2);
  z << 1.3, 0.7;
  const EpigraphEvaluation v = e.Evaluate(z, true);
  for (int j = 0; j < 2; ++j) {
    Eigen::VectorXd zp = z, zm = z;
    const double h = 1e-6;
    zp[j] += h;
    zm[j] -= h;
    const Eigen::VectorXd fd = (e.Evaluate(zp, false).c - e.Evaluate(zm, false).c) / (2 * h);
    for (Eigen::Index i = 0; i < fd.size(); ++i) {
      EXPECT_NEAR(v.jacobian(i, j), fd[i], kJacobianTol * std::max(1.0, std::abs(fd[i])))
          << "row " << i << " col " << j;
    }
  }
}

TEST(Tuner, SameBytesForAnyThreadCountAndRun) {
  TunerOptions o;
  o.random_starts = 3;
  o.seed = 7;
  o.threads = 1;
  const TunerResult a = Tune(CompetingGoals(0.04), o);
  o.threads = 2;
  const TunerResult b = Tune(CompetingGoals(0.04), o);
  const TunerResult c = Tune(CompetingGoals(0.04), o);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), sizeof(double) * a.x.size()), 0);
  EXPECT_EQ(std::memcmp(b.x.data(), c.x.data(), sizeof(double) * b.x.size()), 0);
  EXPECT_EQ(a.best_start, b.best_start);
  EXPECT_EQ(a.certified.worst_soft, b.certified.worst_soft);
}

// The SLSQP stopping rule on relative progress (inner_solver.h): it can only stop earlier
// than the run without it, returns the best point seen (never above the start's value), and
// with stall_window = 0 it is off (the same bytes as the default options).
TEST(InnerSolver, StallRuleStopsNoLaterAndNeverAboveTheStart) {
  const TuningProblem p = CompetingGoals(0.04);
  const Epigraph e(p);
  Eigen::VectorXd z0(2);
  z0 << 0.5, 0.0;
  const double start = e.Evaluate(z0, false).worst_soft;
  InnerOptions plain;
  plain.relative_tolerance = 1e-14;  // runs on its tolerance as long as it can
  InnerOptions off = plain;
  off.stall_window = 0;
  off.stall_progress = 0.5;
  InnerOptions stall = plain;
  stall.stall_window = 3;
  stall.stall_progress = 0.5;  // stops unless 3 evaluations halve the value
  const InnerResult a = SolveInner(e, z0, p.lower, p.upper, plain);
  const InnerResult o = SolveInner(e, z0, p.lower, p.upper, off);
  const InnerResult b = SolveInner(e, z0, p.lower, p.upper, stall);
  EXPECT_EQ(a.evaluations, o.evaluations);
  ASSERT_EQ(a.z.size(), o.z.size());
  EXPECT_EQ(std::memcmp(a.z.data(), o.z.data(), sizeof(double) * a.z.size()), 0);
  EXPECT_LE(b.evaluations, a.evaluations);
  EXPECT_LE(b.worst_soft, start);
  EXPECT_LE(a.worst_soft, b.worst_soft);
}

// An epigraph problem of one's own (EpigraphProblem): minimise max(f1, f2) subject to
// x2 >= 1/2, with f1 = (x1 - 1)^2 + x2^2 and f2 = (x1 + 1)^2 + x2^2. The max has a kink on
// x1 = 0, where the minimax point lies: x = (0, 1/2), value 1.25. The constraint is passed as
// the stability row (max_abscissa = 1/2 - x2, the merit order's violation).
class TwoBowls : public EpigraphProblem {
 public:
  int num_params() const override { return 2; }
  int num_constraints() const override { return 3; }
  EpigraphEvaluation Evaluate(const Eigen::VectorXd& z, bool) const override {
    const double x1 = z[0], x2 = z[1], t = z[2];
    EpigraphEvaluation e;
    const double f1 = (x1 - 1) * (x1 - 1) + x2 * x2, f2 = (x1 + 1) * (x1 + 1) + x2 * x2;
    e.c.resize(3);
    e.c << f1 - t, f2 - t, 0.5 - x2;
    e.jacobian.resize(3, 3);
    e.jacobian << 2 * (x1 - 1), 2 * x2, -1,  //
        2 * (x1 + 1), 2 * x2, -1,            //
        0, -1, 0;
    e.worst_soft = std::max(f1, f2);
    e.max_abscissa = 0.5 - x2;
    return e;
  }
};

TEST(InnerSolver, SolvesAnEpigraphProblemOfItsOwnAtTheKink) {
  const TwoBowls problem;
  Eigen::VectorXd z0(3);
  z0 << 0.7, 2.0, 0.0;  // feasible in x; t is set by the solver
  const Eigen::VectorXd bound = Eigen::VectorXd::Constant(2, 10.0);
  InnerOptions o;
  o.relative_tolerance = 1e-10;
  const InnerResult r = SolveInner(problem, z0, -bound, bound, o);
  EXPECT_NEAR(r.z[0], 0.0, 1e-6);
  EXPECT_NEAR(r.z[1], 0.5, 1e-6);
  // Near the kink the max is 1.25 + 2 |x1| + (x2 - 1/2), so x within 1e-6 puts it within 3e-6.
  EXPECT_NEAR(r.worst_soft, 1.25, 3e-6);
  EXPECT_LE(r.violation, 1e-9);
}

TEST(Tuner, IpoptReachesTheSameOptimum) {
  TunerOptions o;
  o.random_starts = 1;
  o.inner.solver = Solver::kIpopt;
  const TunerResult r = Tune(CompetingGoals(0.25), o);
  EXPECT_NEAR(r.certified.worst_soft, 0.5, 1e-4);
}

TEST(Tuner, RejectsInconsistentProblems) {
  TuningProblem p = CompetingGoals(0.25);
  p.upper.resize(2);
  EXPECT_THROW(Tune(p, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ftc::tuner
