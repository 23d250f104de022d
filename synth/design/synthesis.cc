#include "synth/design/synthesis.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

namespace ftc::design {

tuner::TuningProblem MakeTuningProblem(const LoopDesign& design) {
  tuner::TuningProblem p;
  const control::GainSurface& s = design.surface;
  p.num_params = s.NumFree();
  p.initial = s.FreeValues();  // the config's start values (0 by default)
  p.lower = Eigen::VectorXd::Constant(p.num_params, -1e4);
  p.upper = Eigen::VectorXd::Constant(p.num_params, 1e4);
  p.start_scale.resize(p.num_params);
  const Eigen::MatrixXd& k0 = s.Coefficient(0);
  for (int i = 0; i < p.num_params; ++i) {
    const auto& slot = s.FreeSlots()[static_cast<std::size_t>(i)];
    p.start_scale[i] =
        std::max({1.0, std::abs(k0(slot.row, slot.col)), std::abs(p.initial[i])});
  }
  const goals::ControllerPorts ports{{multicopter::kControlSignal},
                                     {multicopter::kMeasurementSignal}};
  for (const auto& point : design.points) {
    tuner::TuningPoint tp;
    tp.goals = point.goals;
    tp.gain = s.AtGamma(point.gamma);
    tp.label = point.gamma;
    const lti::Interconnection model =
        multicopter::BuildLoopModel(design.loop.kind, point.gamma, design.model_options);
    const lti::StateSpace P = model.IoTransfer(ports.controls, ports.measurements);
    tp.stability_plant = goals::GoalPlant{P, 0, 0};
    p.points.push_back(std::move(tp));
  }
  return p;
}

control::LoopGains GainsFromParameters(const LoopDesign& design, const Eigen::VectorXd& x) {
  control::GainSurface s = design.surface;
  s.SetFreeValues(x);
  control::LoopGains g;
  g.loop = design.loop.name;
  g.gain_names = design.loop.gain_names;
  for (int j = 0; j <= s.degree(); ++j) g.coefficients.push_back(s.Coefficient(j).row(0));
  return g;
}

std::vector<std::string> DescribeFailures(const tuner::TuningProblem& problem,
                                          const tuner::TunerResult& result) {
  std::vector<std::string> out;
  const tuner::CertifiedValues& c = result.certified;
  if (c.abscissa.size() != problem.points.size() || c.values.size() != problem.points.size()) {
    out.push_back(fmt::format("the optimiser returned no certified values ({} of {} models)",
                              c.abscissa.size(), problem.points.size()));
    return out;
  }
  for (std::size_t p = 0; p < problem.points.size(); ++p) {
    const auto& point = problem.points[p];
    const double a = c.abscissa[p];
    if (!(a < -problem.min_decay)) {
      out.push_back(fmt::format("model gamma = {:g}: unstable, spectral abscissa {:.6g} (required < -{:g})",
                                point.label, a, problem.min_decay));
    }
    for (std::size_t g = 0; g < point.goals.size() && g < c.values[p].size(); ++g) {
      const goals::Requirement& req = point.goals[g].requirement();
      const double v = c.values[p][g];
      if (req.hard && !(v <= 1.0)) {
        out.push_back(fmt::format("model gamma = {:g}: hard goal {} ({}) = {:.6g} (required <= 1)",
                                  point.label, req.id, goals::GoalTypeName(req.type), v));
      }
    }
  }
  if (out.empty() && !result.feasible) out.push_back("the optimiser reported failure");
  return out;
}

SynthesisResult Synthesize(const config::DesignConfig& config, const tuner::TunerOptions& options,
                           const TuneFunction& tune) {
  SynthesisResult out;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& loop : config.loops) {
    const auto t1 = std::chrono::steady_clock::now();
    const LoopDesign design = BuildLoopDesign(config, loop);
    const tuner::TuningProblem problem = MakeTuningProblem(design);
    if (options.progress) {
      options.progress("loop " + loop.name + ": " + std::to_string(problem.num_params) +
                       " parameters, " + std::to_string(problem.points.size()) + " models");
    }
    LoopSynthesis ls;
    ls.loop = loop.name;
    ls.result = tune(problem, options);
    if (ls.result.x.size() != problem.num_params) {  // a failed optimiser may return nothing
      ls.result.feasible = false;
      ls.result.x = problem.initial;
    }
    ls.gains = GainsFromParameters(design, ls.result.x);
    const control::LoopGains first =
        ls.result.stages.empty() || ls.result.stages.front().x.size() != problem.num_params
            ? ls.gains
            : GainsFromParameters(design, ls.result.stages.front().x);
    if (!ls.result.feasible) ls.failures = DescribeFailures(problem, ls.result);
    ls.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    out.feasible = out.feasible && ls.result.feasible;
    out.schedule.loops.push_back(ls.gains);
    out.first_stage.loops.push_back(first);
    out.loops.push_back(std::move(ls));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ftc::design
