#pragma once
// The paper's multi-model design problem for one loop: the loop models at each design fault
// level gamma_m (synth/multicopter/loop_model.h), every requirement that applies to the loop
// as a goal on each model (synth/goals/goal.h), and the loop's gain surface
// (synth/control/gain_surface.h) with its fixed coefficients. The tuner sees only the goals
// and, per model, the gain as an affine function of the free parameters.

#include <string>
#include <vector>

#include "synth/config/design_config.h"
#include "synth/control/gain_schedule.h"
#include "synth/control/gain_surface.h"
#include "synth/goals/goal.h"
#include "synth/multicopter/loop_model.h"

namespace ftc::design {

struct DesignPoint {
  double gamma = 0.0;
  std::vector<goals::Goal> goals;  // one per applicable requirement, in file order
};

struct LoopDesign {
  config::LoopConfig loop;
  multicopter::LoopModelOptions model_options;
  std::vector<goals::Requirement> requirements;  // those that apply to this loop
  control::GainSurface surface;                  // 1 x (n + 1), fixed entries set
  std::vector<DesignPoint> points;               // at the design gammas

  // The controller gain of the loop model (goal_plant.h's K) from the paper-convention
  // gains [K_1 ... K_n, K_i]: the loop model's measurement vector carries the signs, so the
  // two coincide (a 1 x (n+1) matrix).
  static Eigen::MatrixXd ControllerGain(const Eigen::RowVectorXd& paper_gains) {
    return paper_gains;
  }
};

// The default frequency grid of the goals: 30 points per decade over [1e-3, 1e4] rad/s.
std::vector<double> DefaultFrequencyGrid();

// Builds the models and goals of one loop of a configuration.
LoopDesign BuildLoopDesign(const config::DesignConfig& config, const config::LoopConfig& loop,
                           const std::vector<double>& grid = DefaultFrequencyGrid());

// The goals of a loop at an arbitrary gamma in [0, 1] (for Table 3 columns that are not design
// points).
DesignPoint BuildDesignPoint(const LoopDesign& design, double gamma,
                             const std::vector<double>& grid = DefaultFrequencyGrid());

}  // namespace ftc::design
