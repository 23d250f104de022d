#pragma once
// H-infinity norm of a large sparse system with a low-rank update (sparse_system.h),
//
//   ||G||_inf = sup_{w >= 0} sigma_max(G(jw)),   G(s) = D_cl + C_cl (sI - A_cl)^{-1} B_cl,
//
// by sampling and local refinement, with an exact certificate where the state is small.
//
// Method:
//   1. sigma_max(G(jw)) (sparse_frequency_response.h: sparse LU of jwI - A, Woodbury for the
//      update, Golub-Kahan-Lanczos) at w = 0 and on a logarithmic grid of points_per_decade
//      points per decade over [w_high 10^-decades, w_high], w_high = 10 |A_cl|_1 (the 1-norm
//      bounds every eigenvalue of A_cl, so the grid reaches a decade past the fastest pole),
//      and sigma_max(D_cl), the limit as w -> infinity.
//      Besides, w = b for every eigenvalue a + jb of A_cl in `resonances` (the caller's: a
//      lightly damped pole gives a peak of width about |a| at w = b, which the grid steps over
//      unless it lands on it) whose width is below the grid's spacing, 4 |a| < (10^h - 1) b,
//      h = 1 / points_per_decade (|a| taken as at least 1e-9 b; one sample per peak: a value
//      within half a width of another's is the same).
//   2. Local refinement: golden-section search for a maximum of sigma_max(G(jw)) over
//      log w in [w_{k-1}, w_{k+1}] around each of the refine_peaks best local grid maxima
//      (J. Kiefer, "Sequential minimax search for a maximum", Proc. AMS 4 (1953) 502-506),
//      and over [b - 4 |a|, b + 4 |a|] around each resonance of step 1, until the bracket is
//      narrower than refine_tolerance in log w, each evaluation warm-started from the previous
//      right singular vector.
//   The result `norm` is the largest value evaluated, attained at `peak_frequency`: a true lower
//   bound on sup_w sigma_max(G(jw)) (each value is itself a lower bound, see the Lanczos
//   residual in sparse_frequency_response.h). Sampling can miss a peak narrower than the grid
//   spacing; nothing in steps 1-2 bounds the norm from above, and they do not test stability.
//   3. Certificate, when nx <= certify_max_states: the dense closed loop (ToDense) goes to
//      lti::HinfNorm (Bruinsma-Steinbuch level sets on the 2nx x 2nx Hamiltonian, hinf_norm.h),
//      which decides stability and returns the norm within (1 + 2 tol); `certified` is then
//      true, `upper_bound` = (1 + 2 tol) times its norm, and when its peak beats the sampled one
//      (a missed peak: `sampling_missed_peak`) that frequency is re-evaluated by the sparse path
//      and the larger value kept. Above the threshold `certified` and `stability_checked` are
//      false and upper_bound is +infinity. The default threshold 600 covers the COMPleib HF2D
//      plants up to 541 states; the dense Hamiltonian costs O(nx^3) time and 64 nx^2 bytes
//      (bench/compleib/README.md has the measured seconds).
//
// Preconditions: sys.Validate() is empty, points_per_decade >= 1, decades > 0,
// refine_peaks >= 0, refine_tolerance > 0 (std::invalid_argument otherwise). When some grid
// frequency is a pole of A or A_cl (a singular LU), the norm is +infinity.

#include <complex>
#include <limits>
#include <vector>

#include "synth/lti/sparse_frequency_response.h"
#include "synth/lti/sparse_system.h"

namespace ftc::lti {

struct SparseHinfNormOptions {
  int points_per_decade = 8;
  double decades = 10.0;
  int refine_peaks = 3;
  // Golden section stops when the bracket in log10 w is narrower than this.
  double refine_tolerance = 1e-9;
  // Dense certificate up to this many states (0: never).
  int certify_max_states = 600;
  // Relative tolerance of the dense certificate (HinfNormOptions::relative_tolerance).
  double certify_tolerance = 1e-10;
  // Eigenvalues of A_cl near the imaginary axis, each sampled and refined (header, steps 1
  // and 2); empty: the grid alone.
  std::vector<std::complex<double>> resonances;
  SparseResponseOptions response;
};

struct SparseHinfNormResult {
  // The largest sigma_max(G(jw)) evaluated (the certificate's peak included): a lower bound.
  double norm = 0.0;
  // Where norm is attained (rad/s); +infinity when it is sigma_max(D_cl), the w -> inf limit.
  double peak_frequency = 0.0;
  // The value found by steps 1-2 alone, before the certificate.
  double sampled_norm = 0.0;
  double sampled_peak_frequency = 0.0;
  // Step 3 ran (nx <= certify_max_states) and converged; then norm <= sup <= upper_bound.
  bool certified = false;
  double upper_bound = std::numeric_limits<double>::infinity();
  bool sampling_missed_peak = false;
  // Stability of A_cl, decided only by the certificate.
  bool stability_checked = false;
  bool stable = false;
  // The refined local maxima of step 2 (at most refine_peaks, and one per resonance sampled,
  // largest first): each the largest value evaluated in its golden-section bracket and where.
  struct Peak {
    double frequency = 0.0;
    double value = 0.0;
  };
  std::vector<Peak> local_peaks;
  // sigma_max evaluations (sparse LU factorisations) and Lanczos steps over all of them.
  int evaluations = 0;
  long lanczos_iterations = 0;
};

SparseHinfNormResult SparseHinfNorm(const SparseLowRankSystem& sys,
                                    const SparseHinfNormOptions& options = {});

}  // namespace ftc::lti
