#pragma once
// The closed-loop pole region goal (systune's TuningGoal.Poles):
//
//   Re(p) < -MinDecay,   Re(p) < -MinDamping |p|,   |p| < MaxFrequency
//
// for every pole p of the closed-loop state matrix A_c = A + B2 K (I - D22 K)^{-1} C2 of a
// GoalPlant. Its normalised value (ours; systune does not publish one, see docs/goals.md) is
// the worst ratio over the poles
//
//   f = max_p max( MinDecay / (-Re p),  MinDamping / zeta(p),  |p| / MaxFrequency ),    (1)
//   zeta(p) = -Re(p) / |p|,
//
// each term present only when its bound is set (> 0, finite), and f = +infinity when some pole
// has Re p >= 0. f <= 1 exactly when every pole lies in the region. With the paper's nominal
// x-pitch poles (-2.25 +- 3.85j has zeta = 0.505) and MinDamping 0.6, (1) gives 1.19, the
// paper's Table 2 value for requirement 3.
//
// Gradient: for a simple eigenvalue p with right/left eigenvectors x, y (y^H x = 1),
//   dp = y^H dA_c x = (y^H Bk) dK (Ck x)       (goal_plant.h: dA_c = Bk dK Ck),
// and (1) is differentiated through Re p, Im p at the active pole and term. Left eigenvectors
// are the rows of V^{-1} (V the right eigenvector matrix), valid when A_c is diagonalisable;
// at a defective eigenvalue the gradient is not defined and the value alone is meaningful.

#include <Eigen/Dense>
#include <complex>
#include <limits>

#include "synth/goals/goal_plant.h"

namespace ftc::goals {

struct PoleRegion {
  double min_decay = 0.0;
  double min_damping = 0.0;
  double max_frequency = std::numeric_limits<double>::infinity();
};

struct PoleGoalValue {
  double value = 0.0;
  std::complex<double> worst_pole{0.0, 0.0};
  Eigen::MatrixXd dK;  // df/dK, when requested and defined
};

// (1) for one pole (no gradient).
double PoleRatio(std::complex<double> p, const PoleRegion& region);

PoleGoalValue EvaluatePoleGoal(const GoalPlant& plant, const PoleRegion& region,
                               const Eigen::MatrixXd& K, bool with_gradient);

// The spectral abscissa max Re(p) of the closed loop and its gradient with respect to K
// (d Re p = Re((y^H Bk) dK (Ck x)) at the rightmost pole), for the tuner's stability
// constraint max Re(p) <= -MinDecay.
struct SpectralAbscissaValue {
  double value = 0.0;
  Eigen::MatrixXd dK;
};
SpectralAbscissaValue ClosedLoopSpectralAbscissa(const GoalPlant& plant, const Eigen::MatrixXd& K,
                                                 bool with_gradient);

}  // namespace ftc::goals
