#pragma once
// The last gate before a design's outputs are written: an independent check that the final
// gains stabilise every design model (docs/decisions.md: "never a header with gains that fail
// the stability check").
//
// For each loop of the configuration and each design fault level gamma_m, the loop model
// (synth/multicopter/loop_model.h) from the controls to the measurements, P = (A, B, C, D), is
// closed by the loop's scheduled gain K = K(gamma_m) = sum_j K_j gamma_m^j (the gains as they
// go into the header) in the positive-feedback convention u = K y of goals/goal_plant.h:
//
//   A_cl = A + B K (I - D K)^{-1} C ,      alpha = max Re eig(A_cl)   (spectral abscissa)
//
// and the model passes when alpha < -kStabilityTolerance. The computation shares nothing with
// the tuner's certification but the loop models: A_cl is formed here and its eigenvalues come
// from Eigen's real Schur decomposition (EigenSolver). The tolerance 1e-8 1/s is ten times
// below the tuner's stability margin (tuning_problem.h, min_decay = 1e-7), so a design the tuner
// certified passes with room for the eigenvalue error of a second solver (about 1e-14 ||A_cl||
// on these 5-state models), and a closed loop on the imaginary axis (alpha = 0, e.g. zero
// gains on the integrator chain) fails. Non-finite gains, a singular I - D K or a missing loop
// fail as well (alpha reported as NaN or +inf).

#include <string>
#include <vector>

#include "synth/config/design_config.h"
#include "synth/control/gain_schedule.h"

namespace ftc::design {

inline constexpr double kStabilityTolerance = 1e-8;  // 1/s: stable iff alpha < -1e-8

struct ModelStability {
  std::string loop;
  double gamma = 0.0;
  double abscissa = 0.0;  // +inf when the loop has no gains or I - D K is singular
  bool stable = false;
};

struct StabilityCheck {
  std::vector<ModelStability> models;  // loops and design gammas in configuration order
  bool stable = true;                  // every model stable
  // One line per failing model: "loop x_pitch, model gamma = 0.8: spectral abscissa 0.0123 >= -1e-08".
  std::vector<std::string> Failures() const;
};

StabilityCheck CheckClosedLoopStability(const config::DesignConfig& config,
                                        const control::GainSchedule& schedule);

}  // namespace ftc::design
