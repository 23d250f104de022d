#pragma once
// The tuner's stabilisation phase (tuner.h): from a point x0 at which some model's closed loop
// is unstable, minimise the worst spectral abscissa over the models,
//
//     phi(x) = max_p alpha(A_cl,p(K_p(x))),    alpha(M) = max Re(lambda(M)),            (1)
//
// by nonsmooth BFGS (nonsmooth_bfgs.h), as HIFOO's first phase does for one plant (Burke,
// Henrion, Lewis and Overton, "HIFOO - a MATLAB package for fixed-order controller design and
// H-infinity optimization", IFAC ROCOND 2006). The gradient of (1) is that of the active model's
// abscissa (goals::ClosedLoopSpectralAbscissa: the eigenvalue's derivative along dA_cl),
// chained through the model's affine gain; phi is nonsmooth where two models or two eigenvalues
// tie, which the BFGS of Lewis and Overton tolerates.
//
// The run stops at phi <= target. A start with a multiple eigenvalue (e.g. K = 0 on a chain of
// integrators, where alpha is not Lipschitz) can stall above it; then up to `retries` further
// runs start from the best point so far plus sigma_i N(0, 1), sigma_i = max(start_scale_i,
// 0.1 max(1, |x_i|)), drawn from a 64-bit Mersenne twister seeded with `seed` (the same for any
// thread count). Points are clamped to the parameter bounds. The phase evaluates phi at most
// max_evaluations times over all its runs, like one refinement round of the inner solver (past
// that, phi reads +inf, so the line search stops and the run ends with its best point).
#include <Eigen/Dense>
#include <cstdint>

#include "synth/tuner/tuning_problem.h"

namespace ftc::tuner {

struct StabiliseResult {
  Eigen::VectorXd x;             // the best point seen (lowest phi), within the bounds
  double abscissa_before = 0.0;  // phi(x0)
  double abscissa = 0.0;         // phi(x)
  int evaluations = 0;           // of phi (each: one eigendecomposition per model), x0's included
  int runs = 0;                  // BFGS runs (1 + retries used)
};

// phi of (1) at x, and its gradient with respect to x (the active model's).
double WorstSpectralAbscissa(const TuningProblem& problem, const Eigen::VectorXd& x,
                             Eigen::VectorXd* gradient = nullptr);

// The target of the phase: -max(10 min_decay, 1e-3 max(1, rho)), rho the largest |eigenvalue|
// of the models' open-loop state matrices (a margin on the scale of the plants, as in HIFOO, so
// that the first rounds of the tuner do not start on the stability boundary).
double StabiliseTarget(const TuningProblem& problem);

StabiliseResult Stabilise(const TuningProblem& problem, const Eigen::VectorXd& x0, double target,
                          int retries, std::uint64_t seed, int max_evaluations = 400);

}  // namespace ftc::tuner
