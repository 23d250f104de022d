#pragma once
// The epigraph form of the tuning problem (tuning_problem.h) over the grid values of the goals:
//
//   minimise t over z = [x; t]
//   subject to  c_{p,g}(z) = f^grid_{p,g}(x) - t <= 0     soft goals
//               c_{p,h}(z) = f^grid_{p,h}(x) - 1 <= 0     hard goals
//               c_p(z)     = (alpha_p(x) + MinDecay) / s <= 0   stability, s = 1 rad/s
//
// Each f^grid is the largest value of a goal over its frequency grid (a nonsmooth max of
// smooth functions); its gradient is that of the active grid point (weighted_gain_goal.h eq. 3,
// pole_goal.h), chained to x through the affine gain (control::AffineGain). Values are capped
// at kValueCap so that an unstable intermediate point cannot hand the solver an infinity.
// With no soft goal, the hard goals play the soft role too (minimise their largest value).
// A held soft goal (TuningPoint::held_bounds, a lexicographic stage) is a constraint
// c_{p,g}(z) = f^grid_{p,g}(x) - b_{p,g} <= 0 and leaves the objective; "soft" below means
// soft and not held.
//
// Pointwise form (pointwise = true): every grid frequency of a frequency-domain goal is a
// constraint of its own, c_{p,g,k}(z) = f_{p,g}(x, w_k) - t (or - 1), instead of one row for
// the grid max. The max of smooth functions then reaches the solver as the smooth pieces
// themselves, so an SQP method sees every peak that is active at a minimax point (several
// peaks equalised, the typical H-infinity optimum) rather than zig-zagging between them.
// It has more rows (sum of grid sizes), so it suits problems with few goals and models.
// With exact_peak = true (pointwise form only), each frequency-domain goal has one more row:
// its exact value (goal.h CertifiedWithGradient: the H-infinity norm on the band, gradient at
// the peak, HIFOO's function) minus t, so that no iterate can hide a peak between grid points;
// an unstable iterate gets the capped value there. One H-infinity norm per goal per evaluation.
//
// Threads: the points (models) of an evaluation are independent, so Evaluate runs them under
// ParallelFor (synth/parallel/parallel_for.h) on up to `threads` threads (0: one per hardware
// thread; helpers only as far as the process-wide budget has them free). Each point writes only
// its own rows, and the maxima over the points are taken afterwards in point order, so the
// evaluation is the same bits for any thread count.

#include <Eigen/Dense>
#include <vector>

#include "synth/tuner/tuning_problem.h"

namespace ftc::tuner {

inline constexpr double kValueCap = 1e6;

struct EpigraphEvaluation {
  Eigen::VectorXd c;          // constraint values (m)
  Eigen::MatrixXd jacobian;   // m x (n + 1), when requested
  double worst_soft = 0.0;    // max soft grid value (for progress/merit)
  double worst_hard = 0.0;    // max hard grid value (0 without hard goals)
  double max_abscissa = 0.0;  // max spectral abscissa over points
};

// What the inner solvers (inner_solver.h) need of an epigraph problem: z = [x; t] with
// num_params() entries of x, and the constraint rows c(z) <= 0 with their Jacobian. Besides the
// tuning problem's form (Epigraph below), the sparse static-output-feedback solver poses one on
// its own frequency set (synth/benchmark/sparse_sof.cc).
class EpigraphProblem {
 public:
  virtual ~EpigraphProblem() = default;
  virtual int num_params() const = 0;
  virtual int num_constraints() const = 0;
  // z = [x; t]. worst_soft is the objective's value at x (max over the soft rows' values),
  // worst_hard the hard goals' (0 without), max_abscissa > 0 marks an unstable x.
  virtual EpigraphEvaluation Evaluate(const Eigen::VectorXd& z, bool with_jacobian) const = 0;
};

class Epigraph : public EpigraphProblem {
 public:
  explicit Epigraph(const TuningProblem& problem, bool pointwise = false, bool exact_peak = false,
                    int threads = 1);

  int num_params() const override { return problem_.num_params; }
  int num_constraints() const override { return num_constraints_; }

  // z = [x; t].
  EpigraphEvaluation Evaluate(const Eigen::VectorXd& z, bool with_jacobian) const override;

 private:
  const TuningProblem& problem_;
  bool hard_as_soft_ = false;
  bool pointwise_ = false;
  bool exact_peak_ = false;
  int num_constraints_ = 0;
  int threads_ = 1;
  std::vector<int> first_row_;  // first constraint row of each point
};

}  // namespace ftc::tuner
