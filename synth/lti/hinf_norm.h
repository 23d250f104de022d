#pragma once
// H-infinity norm of a continuous-time LTI system
//
//     ||G||_inf = sup_{w >= 0} sigma_max(G(jw)),   G(s) = D + C (sI - A)^{-1} B,
//
// for an asymptotically stable A (every eigenvalue with Re < 0); +infinity otherwise.
//
// Method: the level-set ("gamma") iteration of
//   [BS]  N.A. Bruinsma and M. Steinbuch, "A fast algorithm to compute the H-infinity norm of a
//         transfer function matrix", Systems & Control Letters 14 (1990) 287-293,
//   [BB]  S. Boyd and V. Balakrishnan, "A regularity result for the singular values of a transfer
//         matrix and a quadratically convergent algorithm for computing its L-infinity norm",
//         Systems & Control Letters 15 (1990) 1-7,
// (equation and theorem numbers of [BS]/[BB] were not checked against the papers, so the
// formulas are written out in full here) built on the characterisation: for gamma > sigma_max(D),
// gamma is a singular value of G(jw) if and only if jw is an eigenvalue of the Hamiltonian
//
//     H(gamma) = [ A - B R^{-1} D^T C        -gamma B R^{-1} B^T        ]
//                [ gamma C^T S^{-1} C        -A^T + C^T D R^{-1} B^T    ],
//
//     R = D^T D - gamma^2 I_nu,   S = D D^T - gamma^2 I_ny   (both negative definite).
//
// The purely imaginary eigenvalues j w_1 < ... < j w_k (w > 0) of H(gamma) therefore split the
// frequency axis into intervals on each of which sigma_max(G(jw)) - gamma has one sign.
//
// Algorithm ([BS] with the midpoint rule of [BB]):
//   1. gamma_lb = max(sigma_max(D), sigma_max(G(0)), sigma_max(G(j w_p))) over the test
//      frequencies w_p = |p| sqrt(max(1/4, 1 - 2 (Re p / |p|)^2)) of the poles p ([BS]; of
//      at most max_test_frequencies of them, below), then a local maximisation of
//      sigma_max(G(jw)) (Brent) around the best test frequency.
//   2. gamma = (1 + 2 tol) gamma_lb ([BS]).
//   3. The eigenvalues (no eigenvectors) of H(gamma), by default through Van Loan's square-
//      reduced method (see HinfNormOptions); keep those with Im > 0 and
//      |Re| <= 1e-2 |lambda| + 100 eps |H|_1 as candidates w_i (a generous sector: a spurious
//      candidate only costs one evaluation, a missed one could lose an interval; hinf_norm.cc
//      says why a narrower test lost a peak).
//   4. sigma_max(G(jm)) at the midpoints m of consecutive candidates (and of 0 and w_1)
//      ([BB]). Every value is verified by evaluation, never inferred from eigenvalues.
//      If none exceeds gamma_lb the iteration stops; otherwise gamma_lb <- the best value,
//      refined by Brent's method inside its interval, and go to 2.
// On return gamma_lb <= ||G||_inf <= (1 + 2 tol) gamma_lb, with gamma_lb = sigma_max(G(j w_peak))
// attained at the returned frequency; the local refinement usually makes the norm exact to
// rounding (about 1e-14 relative away from resonances of damping < 1e-4).
//
// Preconditions: sys.Validate() is empty (std::invalid_argument otherwise);
// 0 <= relative_tolerance < 1, max_iterations >= 1 and max_test_frequencies >= 0
// (std::invalid_argument otherwise).
// Stability: A is declared not asymptotically stable (norm = +inf) when some eigenvalue has
// Re >= -1000 eps max|lambda(A)|, i.e. a pole on the axis within rounding counts as marginal,
// as in SLICOT AB13DD. The state-space A is tested even where B or C hide an unstable mode.
// Balancing: the state is scaled by an exact power-of-two similarity (see frequency_response.h)
// and H(gamma) is balanced the same way before its eigenvalues are computed.

#include <limits>

#include "synth/lti/state_space.h"

namespace ftc::lti {

struct HinfNormOptions {
  // tol above: the returned norm is within a factor (1 + 2 tol) of the supremum.
  double relative_tolerance = 1e-10;
  // Cap on Hamiltonian eigenvalue computations; on reaching it, converged is false and norm is
  // the best lower bound found.
  int max_iterations = 100;
  // Step 3 by Van Loan's square-reduced method (eigenvalues of H^2 from an n x n Hessenberg
  // matrix, about 2.5x fewer flops) when true; by the QR algorithm on the balanced 2n x 2n H
  // when false. Both give the same norm: candidates are verified by evaluation either way.
  // Squaring finds a frequency w only to about eps (|H| / w)^2 relative, so the dense path is
  // used anyway when eps (|H|_1 / min|lambda(A)|)^2 > 1e-9 (stiff systems).
  bool square_reduced = true;
  // The frequency band [frequency_low, frequency_high] (rad/s) over which the supremum is
  // taken (systune's Focus); the default is the whole axis. Every evaluation is clamped into
  // the band and the band edges join the imaginary-axis crossings in step 4, so the
  // certificate holds on the band: sup over the band <= (1 + 2 tol) norm. When the band does
  // not reach infinity, sigma_max(D) is no lower bound and the high edge is evaluated instead.
  // Need 0 <= frequency_low < frequency_high (frequency_high may be +infinity).
  double frequency_low = 0.0;
  double frequency_high = std::numeric_limits<double>::infinity();
  // Step 1 evaluates the test frequency of every pole (Im p >= 0) while there are at most this
  // many; above, it evaluates at most this many, chosen by increasing damping ratio and one
  // per half-power band (lti::RepresentativePoles, poles.h). The test frequencies only seed
  // gamma_lb: the certificate and the tolerance above do not depend on them, only the number
  // of iterations does. The cap matters where an evaluation is costly against a Hamiltonian
  // eigenvalue computation: each is O(n^2 nw), so n of them cost O(n^3 nw) against O(n^3) for
  // an iteration. On a 256-state closed loop with 256 inputs (the HF2D9_M256 plant of
  // bench/compleib, under load) the whole call took 243 evaluations and 18 s uncapped, 10
  // evaluations and 3.3 s capped, to the same norm in one iteration each. Need >= 0.
  int max_test_frequencies = 64;
};

struct HinfNormResult {
  // ||G||_inf; +infinity when A is not asymptotically stable.
  double norm;
  // rad/s where sigma_max(G(j peak_frequency)) = norm: 0 for a DC peak (and for a static gain),
  // +infinity when the supremum is only approached as w -> infinity (the D term), NaN when the
  // system is unstable.
  double peak_frequency;
  // All eigenvalues of A with Re < -1000 eps max|lambda| (see above).
  bool stable;
  // Hamiltonian eigenvalue computations used (0 for a static gain or an unstable system).
  int iterations;
  // False only when max_iterations was reached before the stopping test held.
  bool converged = true;
  // Evaluations of sigma_max(G(jw)) used (test frequencies, bracketing, Brent, midpoints).
  int evaluations = 0;
};

HinfNormResult HinfNorm(const StateSpace& sys, const HinfNormOptions& options = {});

}  // namespace ftc::lti
