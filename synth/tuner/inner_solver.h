#pragma once
// Local solvers of the epigraph problem (epigraph.h) on fixed frequency grids.
//
//  - kSlsqp: NLopt's SLSQP (D. Kraft, "A software package for sequential quadratic
//    programming", DFVLR-FB 88-28, 1988): a dense SQP with BFGS Hessian, suited to a few
//    dozen variables and a few hundred constraints.
//  - kIpopt: Ipopt (A. Waechter and L. T. Biegler, "On the implementation of an interior-point
//    filter line-search algorithm for large-scale nonlinear programming", Math. Prog. 106,
//    2006) with a limited-memory quasi-Newton Hessian.
//
// Both see the same smooth pieces (the active grid points) and report the best point they
// evaluated by the merit order: smaller constraint violation (stability and hard goals) first,
// then smaller worst soft value.

#include <Eigen/Dense>
#include <string>

#include "synth/tuner/epigraph.h"

namespace ftc::tuner {

enum class Solver { kSlsqp, kIpopt };

struct InnerOptions {
  Solver solver = Solver::kSlsqp;
  int max_evaluations = 400;
  double relative_tolerance = 1e-7;  // on x (SLSQP xtol_rel) / Ipopt's tol
  // SLSQP only, a stopping rule on relative progress (0: off, the default): stop when the
  // best point by the merit order (below) is feasible now and stall_window evaluations ago and
  // its worst soft value fell by at most stall_progress (relative) over those evaluations.
  // The best point so far is returned, as at the evaluation limit.
  int stall_window = 0;
  double stall_progress = 0.0;
};

struct InnerResult {
  Eigen::VectorXd z;        // best [x; t]
  double worst_soft = 0.0;  // grid values at z
  double worst_hard = 0.0;
  double violation = 0.0;  // max(0, stability and hard constraints) at z
  int evaluations = 0;
  std::string status;
};

// `lower`/`upper` bound x (t is free). z0 = [x0; t0].
InnerResult SolveInner(const EpigraphProblem& problem, const Eigen::VectorXd& z0,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const InnerOptions& options);

}  // namespace ftc::tuner
