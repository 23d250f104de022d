#include "synth/tuner/tuner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <stdexcept>

#include "synth/tuner/parallel_for.h"

namespace ftc::tuner {
namespace {

bool Better(const CertifiedValues& a, const CertifiedValues& b) {
  if (a.stable != b.stable) return a.stable;
  const bool a_hard = a.worst_hard <= 1.0, b_hard = b.worst_hard <= 1.0;
  if (a_hard != b_hard) return a_hard;
  if (!a_hard && a.worst_hard != b.worst_hard) return a.worst_hard < b.worst_hard;
  return a.worst_soft < b.worst_soft;
}

std::string Value(double v) { return std::isinf(v) ? "Inf" : fmt::format("{:.4g}", v); }

// Start points: the initial point, then normal samples around it (clamped to the bounds),
// drawn in order from one seeded generator so that start k is the same for any thread count.
std::vector<Eigen::VectorXd> StartPoints(const TuningProblem& p, const TunerOptions& o) {
  std::vector<Eigen::VectorXd> starts{p.initial};
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < o.random_starts; ++s) {
    Eigen::VectorXd x = p.initial;
    for (int i = 0; i < p.num_params; ++i) {
      x[i] = std::clamp(p.initial[i] + p.start_scale[i] * normal(rng), p.lower[i], p.upper[i]);
    }
    starts.push_back(std::move(x));
  }
  return starts;
}

StartResult RunStart(TuningProblem problem, int index, const Eigen::VectorXd& x0,
                     const TunerOptions& options, std::mutex& progress_mutex) {
  const int n = problem.num_params;
  StartResult r;
  r.start = index;
  Eigen::VectorXd z(n + 1);
  z.head(n) = x0;
  z[n] = 0.0;
  auto say = [&](const std::string& line) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress(line);
  };
  Eigen::VectorXd best_x;
  CertifiedValues best_certified;
  for (int round = 0; round <= options.max_refinements; ++round) {
    // Built each round: in pointwise form the row count follows the (refined) grids.
    const bool exact_peak =
        options.exact_peak_from_round >= 0 && round >= options.exact_peak_from_round;
    const Epigraph epigraph(problem, options.pointwise_epigraph, exact_peak);
    const InnerResult inner =
        SolveInner(epigraph, z, problem.lower, problem.upper, options.inner);
    z = inner.z;
    r.evaluations += inner.evaluations;
    r.status = inner.status;
    r.x = z.head(n);
    r.certified = Certify(problem, r.x);
    if (round == 0 || Better(r.certified, best_certified)) {
      best_x = r.x;
      best_certified = r.certified;
    }
    // Compare certified and grid values; refine the grids where they differ.
    bool agree = true;
    for (std::size_t p = 0; p < problem.points.size(); ++p) {
      auto& point = problem.points[p];
      const Eigen::MatrixXd K = point.gain.Evaluate(r.x);
      for (std::size_t g = 0; g < point.goals.size(); ++g) {
        auto& goal = point.goals[g];
        if (goal.IsPoleGoal()) continue;  // exact already
        const double certified = r.certified.values[p][g];
        if (!std::isfinite(certified)) continue;  // unstable: the stability constraint acts
        const goals::GoalValue grid = goal.OnGrid(K);
        // Refine where the grid misses the certified value, and wherever a hard goal holds on
        // the grid but not exactly (a hard goal must be met by its certified value).
        const bool misses = certified - grid.value > options.grid_tolerance * std::max(certified, 1e-12);
        const bool hard_violated = goal.requirement().hard && certified > 1.0 && grid.value < certified;
        if (misses || hard_violated) {
          const goals::GoalValue exact = goal.Certified(K);
          goal.AddFrequency(exact.frequency);
          agree = false;
        }
      }
    }
    say(fmt::format("  start {} round {}: Soft = {}, Hard = {}, stable = {}, evaluations = {} ({}){}",
                    index, round, Value(r.certified.worst_soft), Value(r.certified.worst_hard),
                    r.certified.stable ? "yes" : "no", inner.evaluations, inner.status,
                    agree ? "" : " (grids refined)"));
    r.refinements = round;
    if (agree) {
      r.grids_agree = true;
      break;
    }
  }
  r.x = best_x;
  r.certified = best_certified;
  return r;
}

}  // namespace

CertifiedValues Certify(const TuningProblem& problem, const Eigen::VectorXd& x) {
  CertifiedValues c;
  bool any_soft = false;
  for (const auto& point : problem.points) {
    for (const auto& g : point.goals) any_soft = any_soft || !g.requirement().hard;
  }
  for (const auto& point : problem.points) {
    const Eigen::MatrixXd K = point.gain.Evaluate(x);
    std::vector<double> values;
    for (const auto& goal : point.goals) {
      const double v = goal.Certified(K).value;
      values.push_back(v);
      if (!goal.requirement().hard || !any_soft) c.worst_soft = std::max(c.worst_soft, v);
      if (goal.requirement().hard) c.worst_hard = std::max(c.worst_hard, v);
    }
    c.values.push_back(std::move(values));
    const double a = goals::ClosedLoopSpectralAbscissa(point.stability_plant, K, false).value;
    c.abscissa.push_back(a);
    if (!(a < -problem.min_decay)) c.stable = false;
  }
  return c;
}

TunerResult Tune(const TuningProblem& problem, const TunerOptions& options) {
  if (problem.num_params < 0 || problem.initial.size() != problem.num_params ||
      problem.lower.size() != problem.num_params || problem.upper.size() != problem.num_params ||
      problem.start_scale.size() != problem.num_params) {
    throw std::invalid_argument("Tune: parameter vectors must all have num_params entries");
  }
  const std::vector<Eigen::VectorXd> starts = StartPoints(problem, options);
  TunerResult result;
  result.starts.resize(starts.size());
  std::mutex progress_mutex;
  ParallelFor(static_cast<int>(starts.size()), options.threads, [&](int s) {
    result.starts[static_cast<std::size_t>(s)] =
        RunStart(problem, s, starts[static_cast<std::size_t>(s)], options, progress_mutex);
  });
  int best = 0;
  for (int s = 1; s < static_cast<int>(starts.size()); ++s) {
    if (Better(result.starts[static_cast<std::size_t>(s)].certified,
               result.starts[static_cast<std::size_t>(best)].certified)) {
      best = s;
    }
  }
  result.best_start = best;
  result.x = result.starts[static_cast<std::size_t>(best)].x;
  result.certified = result.starts[static_cast<std::size_t>(best)].certified;
  result.feasible = result.certified.stable && result.certified.worst_hard <= 1.0;
  return result;
}

}  // namespace ftc::tuner
