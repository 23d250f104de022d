#include "synth/design/design_problem.h"

#include "synth/lti/frequency_response.h"

namespace ftc::design {

std::vector<double> DefaultFrequencyGrid() { return lti::LogSpace(1e-3, 1e4, 71); }

DesignPoint BuildDesignPoint(const LoopDesign& design, double gamma,
                             const std::vector<double>& grid) {
  DesignPoint point;
  point.gamma = gamma;
  const lti::Interconnection model =
      multicopter::BuildLoopModel(design.loop.kind, gamma, design.model_options);
  const goals::ControllerPorts ports{{multicopter::kControlSignal},
                                     {multicopter::kMeasurementSignal}};
  for (const auto& r : design.requirements) point.goals.emplace_back(r, model, ports, grid);
  return point;
}

LoopDesign BuildLoopDesign(const config::DesignConfig& config, const config::LoopConfig& loop,
                           const std::vector<double>& grid) {
  const int n = static_cast<int>(loop.gain_names.size());
  LoopDesign d{loop, config.ModelOptions(), {}, control::GainSurface(loop.name, 1, n, loop.degree), {}};
  for (const auto& r : config.requirements.requirements) {
    if (r.AppliesTo(loop.name)) d.requirements.push_back(r);
  }
  for (std::size_t j = 0; j < loop.initial.size(); ++j) {
    d.surface.SetCoefficient(static_cast<int>(j), loop.initial[j]);
  }
  for (const auto& f : loop.fixed) {
    Eigen::MatrixXd c = d.surface.Coefficient(f.power);
    for (const auto& [index, value] : f.entries) {
      c(0, index) = value;
    }
    d.surface.SetCoefficient(f.power, c);
    for (const auto& [index, value] : f.entries) d.surface.SetFixed(f.power, 0, index, true);
  }
  for (double gamma : config.design_gammas) d.points.push_back(BuildDesignPoint(d, gamma, grid));
  return d;
}

}  // namespace ftc::design
