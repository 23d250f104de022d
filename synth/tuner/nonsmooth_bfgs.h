#pragma once
// BFGS for nonsmooth, locally Lipschitz functions (Lewis and Overton, "Nonsmooth optimization
// via quasi-Newton methods", Math. Programming 141, 2013: the method of HIFOO). Used by the
// tuner's stabilisation phase (stabilise.h) and by the static-output-feedback driver.
//
// Iteration: d = -H g; find t with
//   f(x + t d) <= f(x) + c1 t g'd   and   g(x + t d)'d >= c2 g'd    (c1 = 1e-4, c2 = 0.5)
// by doubling/bisection (at most 40 trials; f may be +inf, e.g. an H-infinity norm at an
// unstable point: the step is then bisected); then the BFGS update of the inverse Hessian H
// with s = t d, y = g_new - g (skipped when s'y <= 0; H scaled by s'y / y'y at its first
// update, as HIFOO).
// The first trial step is shortened to length first_step: near the stability boundary the
// gradient is huge, and 40 bisections of t = 1 along it may not get back to a decrease.
// When `stall` consecutive steps each decrease f by at most rel_tol |f|, H is reset to the
// identity (at most max_restarts times: BFGS on a nonsmooth f often crawls along a kink with
// an ill-conditioned H, and a fresh gradient step escapes), and after that the run stops.
// Progress window (window > 0): stops after iteration k >= window when
//   f_k > (1 - window_progress) f_{k - window},
// f_k the value after iteration k (f_0 at x0; the values never increase), i.e. when the last
// `window` iterations together lowered f by at most window_progress (relative; f > 0): steps
// that each gain a little more than rel_tol but add up to nothing (the same rule as SLSQP's
// stall_window, inner_solver.h).
// Also stops at f <= target, when no trial step decreases f, after max_iterations, or when
// `stop` (if set) returns true before an iteration (reason "stopped": a caller's time limit);
// returns the best point seen.
#include <Eigen/Dense>

#include <functional>
#include <limits>

namespace ftc::tuner {

// A value and its gradient (the gradient of the active smooth piece where f is nonsmooth).
struct ValueAt {
  double value;
  Eigen::VectorXd gradient;
};
using Objective = std::function<ValueAt(const Eigen::VectorXd&)>;

struct BfgsResult {
  Eigen::VectorXd x;  // the best point seen
  double value = 0.0;
  int evaluations = 0;
  int iterations = 0;
  const char* reason = "max iterations";
};

// The progress window above (window 0: off).
struct BfgsWindow {
  int window = 0;
  double window_progress = 0.0;
};

BfgsResult Bfgs(const Objective& fun, Eigen::VectorXd x, double target, int max_iterations,
                double rel_tol = 0.0, int stall = 0,
                double first_step = std::numeric_limits<double>::infinity(), int max_restarts = 0,
                BfgsWindow window = {}, const std::function<bool()>& stop = {});

}  // namespace ftc::tuner
