#pragma once
// The structured multi-model H-infinity tuner (what systune does), for any problem of
// tuning_problem.h. Algorithm (design.md, "The tuner"):
//
//  for each start s (the given initial point, then `random_starts` seeded random points):
//    repeat (at most max_refinements + 1 times):
//      1. solve the epigraph problem (epigraph.h) on the current frequency grids with the
//         inner solver (inner_solver.h), warm-started at the previous solution;
//      2. certify: every goal at every point evaluated exactly (goal.h Certified: exact
//         H-infinity norms on the goal's band, closed-loop stability included);
//      3. where certified and grid values differ by more than `grid_tolerance` (relative),
//         or a hard goal is met on the grid but not exactly, add the certified peak frequency
//         to that goal's grid; if none differs, stop.
//  the start's result is its best round (certified values compared as between starts: a
//  refined grid can lead the next round to a worse certified point);
//  keep the best start by: stable at every point, then hard goals <= 1, then the smallest
//  certified worst soft value; ties go to the lower start index.
//
// Starts run in parallel (std::thread), each on its own copy of the problem; since every start
// is computed independently and the choice among them is ordered, the result is the same
// for any thread count, and the same bytes for the same input and seed.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "synth/tuner/inner_solver.h"
#include "synth/tuner/tuning_problem.h"

namespace ftc::tuner {

struct TunerOptions {
  int random_starts = 3;
  std::uint64_t seed = 1;
  int threads = 0;                 // 0: std::thread::hardware_concurrency()
  InnerOptions inner;
  double grid_tolerance = 1e-4;    // relative agreement of grid and certified values
  int max_refinements = 8;
  // The pointwise epigraph (epigraph.h): one constraint per grid frequency. Better minimax
  // solutions for problems with few goals and models (e.g. benchmark plants); off by default.
  bool pointwise_epigraph = false;
  // With the pointwise form, from this refinement round on (< 0: never, the default): one more
  // row per frequency-domain goal, its exact value with the gradient at the peak (epigraph.h),
  // so that iterates cannot exploit gaps of the grid when refinement alone keeps chasing new
  // peaks (costs one H-infinity norm per goal and evaluation).
  int exact_peak_from_round = -1;
  // Progress lines ("Display = 'iter'"); called from one thread at a time, never when null.
  std::function<void(const std::string&)> progress;
};

struct CertifiedValues {
  // values[p][g]: goal g at point p, exact.
  std::vector<std::vector<double>> values;
  std::vector<double> abscissa;  // spectral abscissa at each point
  double worst_soft = 0.0;
  double worst_hard = 0.0;       // 0 without hard goals
  bool stable = true;            // every point's abscissa < -min_decay
};

struct StartResult {
  int start = 0;
  Eigen::VectorXd x;
  CertifiedValues certified;
  int evaluations = 0;
  int refinements = 0;
  bool grids_agree = false;      // grid and certified values agree to grid_tolerance
  std::string status;
};

struct TunerResult {
  Eigen::VectorXd x;             // the best start's parameters
  CertifiedValues certified;
  int best_start = 0;
  std::vector<StartResult> starts;
  bool feasible = false;         // stable and hard goals <= 1
};

// Certified values of every goal at x (exact norms; no gradients).
CertifiedValues Certify(const TuningProblem& problem, const Eigen::VectorXd& x);

TunerResult Tune(const TuningProblem& problem, const TunerOptions& options);

}  // namespace ftc::tuner
