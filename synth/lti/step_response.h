#pragma once
// Step response of a continuous-time state-space system and its time-domain metrics
// (rise time, settling time, overshoot, peak), in the sense of MATLAB's step / stepinfo.
//
// Simulation is exact for a piecewise-constant (here: constant) input: on a uniform grid
// t_k = k h, h = t_final / (n_points - 1), with the input held at u = e_j for t >= 0 and
// zero initial state, the state obeys the zero-order-hold recursion
//
//     x_{k+1} = Ad x_k + Bd u,   Ad = e^{A h},   Bd = (int_0^h e^{A s} ds) B,
//     y_k     = C x_k + D u,
//
// where Ad and Bd are read off one matrix exponential (Van Loan 1978, "Computing integrals
// involving the matrix exponential", IEEE TAC 23(3), Theorem 1):
//
//     expm( [A B; 0 0] h ) = [Ad Bd; 0 I].
//
// The exponential is computed by scaling and squaring with a [13/13] Pade approximant
// (Higham 2005, "The scaling and squaring method for the matrix exponential revisited",
// SIAM J. Matrix Anal. Appl. 26(4), Algorithm 2.3). The recursion makes no time-stepping
// error: samples equal the true response up to rounding in Ad, Bd.

#include <Eigen/Dense>
#include <vector>

#include "synth/lti/state_space.h"

namespace ftc::lti {

// e^M by scaling and squaring with Pade approximants of degree 3, 5, 7, 9 or 13, chosen from
// ||M||_1 against Higham's thresholds theta_m (Higham 2005, Table 2.3 and Algorithm 2.3).
// Backward error below the unit roundoff in exact arithmetic. M must be square and finite.
Eigen::MatrixXd MatrixExponential(const Eigen::MatrixXd& M);

struct StepResponse {
  std::vector<double> t;
  // y[k](i, j): output i at t[k] for a unit step on input j (applied at t = 0, so y[0] = D),
  // zero initial state.
  std::vector<Eigen::MatrixXd> y;
};

// Step response on the uniform grid t_k = k t_final / (n_points - 1), k = 0..n_points-1,
// by the exact ZOH recursion above. Requires t_final > 0, n_points >= 2 and a valid system
// (throws std::invalid_argument otherwise). Works for unstable systems (the samples grow).
StepResponse Step(const StateSpace& sys, double t_final, int n_points);

// A simulation horizon long enough for the step response to settle. Rule:
//   sigma = min over stable poles (Re p < 0) of -Re p   (the slowest stable decay rate),
//   T     = 8 / sigma.
// 8 time constants: the slowest mode's envelope e^{-sigma t} is 3.4e-4 at T, which leaves
// room for a pole of multiplicity 3 (t^2 e^{-t} / 2 falls below 2% at t = 7.5) and for the
// 2% band (first order settles at ln(50) / sigma = 3.9 / sigma).
// If some poles are unstable (Re p > 0), T is capped at 10 / max Re p (the response has
// grown by e^10 by then). If there are no stable poles (or no states), T = 10 s when there
// is no unstable pole to scale with either.
double DefaultStepHorizon(const StateSpace& sys);

struct StepMetricsOptions {
  double rise_low = 0.1;        // rise time from rise_low * final_value ...
  double rise_high = 0.9;       // ... to rise_high * final_value
  double settling_band = 0.02;  // settled when |y - final_value| <= band * |final_value|
};

// Metrics of a SISO step response, with MATLAB stepinfo's conventions for a system model
// (y_init = 0, y_final = the steady-state value):
//   rise_time          first time y reaches rise_high y_f minus first time it reaches
//                      rise_low y_f (a threshold already met at t = 0 counts as t = 0);
//   settling_time      last time |y - y_f| leaves the band settling_band |y_f|; 0 if
//                      always inside, NaN if the last sample is outside (not settled
//                      within the horizon);
//   overshoot_percent  100 max(0, max_t (y(t) - y_f) / y_f)  (sign of y_f accounted for);
//   peak, peak_time    max_t |y(t)| and where it occurs;
//   final_value        y_f (the DC gain D - C A^{-1} B for a system);
//   steady_state_error |1 - y_f| (meaningful for a reference-to-output transfer).
// Every crossing and maximum is located between samples: from samples alone by linear
// interpolation (crossings) and the parabola through the largest sample and its two
// neighbours (maxima); from a system by the cubic Hermite interpolant through the samples
// and the exact derivatives dy/dt = C (A x + B), whose error is below h^4 max|y^(4)| / 384.
// Undefined quantities are NaN; an unstable (or marginally stable) system has every field
// NaN except peak = peak_time = +inf (as stepinfo). y_f = 0 leaves rise time, settling time
// and overshoot NaN (they are relative to y_f).
struct StepMetrics {
  double rise_time;
  double settling_time;
  double overshoot_percent;
  double peak;
  double peak_time;
  double final_value;
  double steady_state_error;
};

// Picks the horizon (DefaultStepHorizon, doubled up to 6 times until the response has
// settled in the first 80% of it) and a grid of at least 4001 points, at least 100 points per
// period of the fastest oscillatory pole and 20 per time constant of the fastest real pole
// (capped at 200001 points), like MATLAB stepinfo(sys), and refines crossings and maxima
// with the Hermite interpolant (above). Requires a SISO system.
StepMetrics ComputeStepMetrics(const StateSpace& siso, const StepMetricsOptions& options = {});

// Metrics of response.y[k](0, 0) against the given final value (no stability check: pass
// NaN as final_value for a response that does not converge).
StepMetrics ComputeStepMetrics(const StepResponse& response, double final_value,
                               const StepMetricsOptions& options = {});

}  // namespace ftc::lti
