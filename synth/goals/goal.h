#pragma once
// A requirement (requirement.h) applied to one model: the requirement's signals resolved in
// the model's interconnection, with the controller's ports left open, give the goal's
// generalised plant (goal_plant.h); the goal then evaluates to its normalised value f
// (f <= 1: satisfied) on a frequency grid with a gradient (for the tuner) or exactly (for
// reports and certification). The formulas of each type are in docs/goals.md:
//
//   tracking   f = || W_e (I - T_{r->y}) ||_inf on the focus band, W_e = 1/MaxError(s)
//   overshoot  f = || T_{r->y} ||_inf / Mp(OS)
//   poles      f = worst pole ratio (pole_goal.h)
//   margins    f = alpha_target || S_u - I/2 ||_inf  (S_u: sensitivity at the points)
//   gain       f = || W T_{from->to} ||_inf, W = 1/max gain
//
// Every frequency-domain goal carries the implicit stability constraint of systune: its
// certified value is +infinity when the closed loop is not asymptotically stable.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "synth/goals/goal_plant.h"
#include "synth/goals/pole_goal.h"
#include "synth/goals/requirement.h"
#include "synth/goals/weighted_gain_goal.h"
#include "synth/lti/interconnect.h"
#include "synth/lti/margins.h"

namespace ftc::goals {

struct ControllerPorts {
  std::vector<std::string> controls;      // controller outputs (external inputs of the model)
  std::vector<std::string> measurements;  // controller inputs (external outputs of the model)
};

class Goal {
 public:
  // Throws std::invalid_argument when a signal is not in the model or sizes disagree.
  Goal(const Requirement& requirement, const lti::Interconnection& model,
       const ControllerPorts& ports, const std::vector<double>& grid);
  // A goal on a generalised plant given directly (e.g. a benchmark plant in LFT form): a
  // weighted-gain goal on its whole w -> z channel (requirement.type kGain, with its weight
  // and focus) or a pole goal (kPoles). Other types need signal names: std::invalid_argument.
  Goal(const Requirement& requirement, const GoalPlant& plant, const std::vector<double>& grid);

  const Requirement& requirement() const { return requirement_; }
  const GoalPlant& plant() const { return plant_; }
  bool IsPoleGoal() const { return requirement_.type == GoalType::kPoles; }
  // The frequency-domain goal (null for a pole goal).
  const WeightedGainGoal* gain_goal() const { return gain_ ? &*gain_ : nullptr; }

  GoalValue OnGrid(const Eigen::MatrixXd& K) const;
  // The grid value at every grid point (WeightedGainGoal::OnGridPoints); a pole goal gives
  // its one value (OnGrid).
  std::vector<GoalValue> OnGridPoints(const Eigen::MatrixXd& K, bool with_gradient) const;
  int NumGridPoints() const { return gain_ ? gain_->NumGridPoints() : 1; }
  // Exact value with its gradient at the peak (WeightedGainGoal::CertifiedWithGradient); a
  // pole goal gives OnGrid (its value is exact).
  GoalValue CertifiedWithGradient(const Eigen::MatrixXd& K) const;
  GoalValue Certified(const Eigen::MatrixXd& K) const;
  void AddFrequency(double w);
  // Evaluations go through plant().memo when it is set (evaluation_memo.h): recorded there,
  // replayed from it.

 private:
  // The memo key's context (evaluation_memo.h): the requirement's id, the grid's size and
  // frequencies.
  std::string MemoContext() const;
  // f(), or its values recorded in plant_.memo under (kind, MemoContext(), K).
  std::vector<GoalValue> Memoised(char kind, const Eigen::MatrixXd& K,
                                  const std::function<std::vector<GoalValue>()>& f) const;

  Requirement requirement_;
  GoalPlant plant_;
  std::optional<WeightedGainGoal> gain_;
};

}  // namespace ftc::goals
