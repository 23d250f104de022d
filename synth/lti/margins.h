#pragma once
// Classical (gain / phase) and disk stability margins of a SISO loop.
//
// Convention: L(s) = C (sI - A)^{-1} B + D is the open-loop transfer at the loop-breaking
// point, closed in negative feedback (u = -L e), so the closed loop has the sensitivity
//
//     S = 1 / (1 + L),   T = L / (1 + L) = 1 - S.
//
// Classical margins (as MATLAB margin / allmargin, Octave control's margin):
//   phase crossover  w_p >= 0 with L(j w_p) real and negative (w_p = 0 if L(0) < 0, and
//                    w_p = +inf if D < 0, the end of the Nyquist curve);
//                    its gain margin is k_p = 1 / |L(j w_p)|: the loop gain k_p L puts a
//                    closed-loop pole on the imaginary axis at j w_p;
//   gain crossover   w_c >= 0 with |L(j w_c)| = 1; its phase margin is
//                    PM = 180 deg + arg L(j w_c), wrapped to (-180, 180].
//   The reported margins are the candidates closest to instability: the k_p with smallest
//   |log k_p| (it may be below 1) and the PM with smallest |PM|.
// They are exact, not read off a frequency grid:
//   * gain crossovers are the imaginary eigenvalues j w of the Hamiltonian of L at gamma = 1
//     (Boyd, Balakrishnan, Kabamba 1989, "A bisection method for computing the H-infinity
//     norm of a transfer matrix", Math. Control Signals Systems 2; theorem
//     numbers not checked against the paper), with
//     R = D^2 - 1 != 0:
//         H = [ A - B R^{-1} D C      -B R^{-1} B^T
//               C^T R^{-1} C        -(A - B R^{-1} D C)^T ];
//     when |D| = 1 (R singular) the same frequencies are taken as the imaginary-axis zeros
//     of L(-s) L(s) - 1 from its Rosenbrock pencil;
//   * phase crossovers are the imaginary-axis zeros of L(s) - L(-s), realised as
//         ( diag(A, -A), [B; B], [C  C], 0 ),
//     i.e. the finite generalised eigenvalues s of the Rosenbrock pencil
//         [A_e - s I, B_e; C_e, 0]   (Emami-Naeini, Van Dooren 1982, Automatica 18(4)),
//     computed by QZ (Eigen::GeneralizedEigenSolver). Decoupling zeros of this non-minimal
//     realisation (e.g. s = 0 when L has an integrator, or the poles of L on the axis) are
//     discarded by evaluating L there.
//   Each candidate is then refined by Newton's method on the scalar function (log|L(jw)| for
//   gain crossovers, Im L(jw) / |L(jw)| for phase crossovers) with dL/dw = -j C (jwI - A)^{-2} B,
//   to a relative step of a few ulps, and kept only if its residual is below 1e-9.
// Limitation: |D| = 1 makes |L(j inf)| = 1; that crossover "at infinity" is not reported.

#include <vector>

#include "synth/lti/state_space.h"

namespace ftc::lti {

struct LoopMargins {
  // Ratio (not dB); +inf when the phase never crosses -180 deg. The smallest |gain| change
  // (above or below 1) that destabilises, as MATLAB margin / allmargin.
  double gain_margin;
  double gain_margin_frequency;   // rad/s (NaN if none, +inf for a crossing at infinity)
  double phase_margin_deg;        // +inf if |L| never crosses 1
  double phase_margin_frequency;  // rad/s (NaN if none)
  // Closed loop 1/(1+L) stable: every eigenvalue of A - B C / (1 + D) in Re s < 0
  // (false if 1 + D = 0, an ill-posed loop).
  bool closed_loop_stable;
};

// Classical margins of the SISO loop L (throws std::invalid_argument if L is not SISO or not
// valid). Margins are reported whether or not the closed loop is stable.
LoopMargins ComputeMargins(const StateSpace& L);

// All crossings, for plots and tests (sorted by frequency; frequencies in rad/s).
struct LoopCrossings {
  std::vector<double> phase_crossover_frequencies;  // L(jw) real and negative
  std::vector<double> gain_margins;                 // 1 / |L(jw)| at each of those
  std::vector<double> gain_crossover_frequencies;   // |L(jw)| = 1
  std::vector<double> phase_margins_deg;            // 180 + arg L(jw), wrapped to (-180, 180]
};
LoopCrossings ComputeAllCrossings(const StateSpace& L);

// Disk margin (Seiler, Packard, Gahinet 2020, "An Introduction to Disk Margins", IEEE
// Control Systems Magazine 40(5), 78-95). The loop is multiplied by a complex gain in the
// disk of "skew" sigma and size alpha:
//     f = (2 + (1 - sigma) delta) / (2 - (1 + sigma) delta),   |delta| <= alpha.
// The largest alpha for which the closed loop stays stable for every such f is
//     alpha_max = 1 / || S + (sigma - 1) / 2 ||_inf    (Seiler et al. 2020),
// which for sigma = 0 is 1 / || (S - T) / 2 ||_inf. The disk meets the real axis at
//     gain_low  = (2 - (1 - sigma) alpha) / (2 + (1 + sigma) alpha),
//     gain_high = (2 + (1 - sigma) alpha) / (2 - (1 + sigma) alpha)   (+inf once
//                  (1 + sigma) alpha >= 2: the disk then becomes a half-plane or the
//                  outside of a disk),
// and the disk phase margin is the angle at which its boundary circle (through g1 = gain_low
// and g2 = the unclamped second real intersection) cuts the unit circle,
//     cos(DPM) = (1 + g1 g2) / (g1 + g2)   (cos(DPM) = g1 when g2 = inf),
// DPM = 180 deg when the circles do not meet. For sigma = 0 this is DPM = 2 atan(alpha / 2),
// gain_high = (2 + alpha) / (2 - alpha) = 1 / gain_low. gain_low is clamped to >= 0.
struct DiskMargin {
  double alpha;                // alpha_max; 0 when the closed loop is unstable
  double gain_low, gain_high;  // disk gain margins (ratios)
  double phase_margin_deg;     // disk phase margin, degrees
  double frequency;            // the critical frequency (peak of the norm), rad/s; NaN if unstable
};

// S is built in state space from L = (A, B, C, D) (requires 1 + D != 0):
//     S = ( A - B C / (1 + D),  B / (1 + D),  -C / (1 + D),  1 / (1 + D) ),
// and the norm is the exact H-infinity norm (hinf_norm.h). Any finite skew is accepted
// (sigma = 0 balanced, sigma > 0 more gain increase than decrease, sigma < 0 the reverse).
// Returns alpha = 0, gains 1, DPM 0 when the closed loop is unstable.
DiskMargin ComputeDiskMargin(const StateSpace& L, double skew = 0.0);

// Balanced (sigma = 0) disk size required by classical targets (the balanced-disk
// conversions above inverted): alpha = max(2 (GM - 1) / (GM + 1), 2 tan(PM / 2)) with
// GM = 10^(gain_margin_db / 20) as a ratio. Requires gain_margin_db >= 0 and
// 0 <= phase_margin_deg < 180. E.g. 12 dB, 45 deg -> max(1.1973, 0.8284) = 1.1973.
double DiskAlphaForTargets(double gain_margin_db, double phase_margin_deg);

// Disk gain/phase margins of a given disk (the conversions above), for any alpha >= 0.
DiskMargin DiskFromAlpha(double alpha, double skew = 0.0);

}  // namespace ftc::lti
