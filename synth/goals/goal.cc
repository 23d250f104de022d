#include "synth/goals/goal.h"

#include <cmath>
#include <stdexcept>

#include "synth/goals/evaluation_memo.h"
#include "synth/lti/minimal_realization.h"

namespace ftc::goals {
namespace {

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The generalised plant from `from` (+ controls) to `to` (+ measurements).
// `openings`: analysis points cut while the goal is measured (systune's Openings).
GoalPlant PlantFor(const lti::Interconnection& model, const ControllerPorts& ports,
                   const std::vector<std::string>& from, const std::vector<std::string>& to,
                   const std::vector<std::string>& openings = {}) {
  lti::StateSpace P =
      model.IoTransfer(Concat(from, ports.controls), Concat(to, ports.measurements), openings);
  // With loops opened, states cut off from the goal's inputs and outputs (an integrator chain
  // whose feedback is open) are not the goal's "stabilised dynamics" (systune): drop them, so
  // that the implicit stability constraint sees only what the goal measures.
  if (!openings.empty()) P = lti::MinimalRealization(P);
  // Names may stand for vector signals: count the controller's ports by what they expand to.
  const lti::StateSpace ports_only = model.IoTransfer(ports.controls, ports.measurements, openings);
  return GoalPlant{P, P.nu() - ports_only.nu(), P.ny() - ports_only.ny()};
}

// diag(w, ..., w) with `copies` copies of a SISO weight.
lti::StateSpace Replicate(const lti::StateSpace& w, int copies) {
  lti::StateSpace out = w;
  for (int k = 1; k < copies; ++k) out = lti::Append(out, w);
  return out;
}

}  // namespace

Goal::Goal(const Requirement& requirement, const lti::Interconnection& model,
           const ControllerPorts& ports, const std::vector<double>& grid)
    : requirement_(requirement) {
  const Requirement& r = requirement_;
  WeightedGainSpec spec;
  spec.band = r.focus;
  switch (r.type) {
    case GoalType::kPoles:
      if (!r.openings.empty()) {
        throw std::invalid_argument("poles goal '" + r.id +
                                    "': openings apply to frequency-domain goals only");
      }
      plant_ = PlantFor(model, ports, {}, {});
      return;
    case GoalType::kTracking: {
      plant_ = PlantFor(model, ports, r.from, r.to, r.openings);
      if (plant_.nw != plant_.nz) {
        throw std::invalid_argument("tracking goal '" + r.id +
                                    "': needs as many references as outputs");
      }
      // Error transfer I - T: negate the goal rows, then add I to D11.
      plant_.P.C.topRows(plant_.nz) *= -1.0;
      plant_.P.D.topRows(plant_.nz) *= -1.0;
      plant_.P.D.topLeftCorner(plant_.nz, plant_.nw) +=
          Eigen::MatrixXd::Identity(plant_.nz, plant_.nw);
      spec.left = Replicate(InverseTrackingErrorBound(r.response_time, r.dc_error, r.peak_error),
                            plant_.nz);
      break;
    }
    case GoalType::kOvershoot:
      plant_ = PlantFor(model, ports, r.from, r.to, r.openings);
      spec.scale = 1.0 / PeakGainForOvershoot(r.max_overshoot_percent, r.overshoot_mapping);
      break;
    case GoalType::kMargins: {
      plant_ = PlantFor(model, ports, r.at, r.at, r.openings);
      // S - I/2: the balanced (skew 0) disk-margin test, alpha_max = 1 / ||S - I/2||_inf.
      plant_.P.D.topLeftCorner(plant_.nz, plant_.nw) -=
          0.5 * Eigen::MatrixXd::Identity(plant_.nz, plant_.nw);
      spec.scale = lti::DiskAlphaForTargets(r.gain_margin_db, r.phase_margin_deg);
      break;
    }
    case GoalType::kGain:
      plant_ = PlantFor(model, ports, r.from, r.to, r.openings);
      if (r.weight.nx() > 0 || r.weight.D.size() > 0) spec.left = Replicate(r.weight, plant_.nz);
      break;
  }
  gain_.emplace(plant_, std::move(spec), grid);
}

Goal::Goal(const Requirement& requirement, const GoalPlant& plant, const std::vector<double>& grid)
    : requirement_(requirement), plant_(plant) {
  if (requirement_.type == GoalType::kPoles) return;
  if (requirement_.type != GoalType::kGain) {
    throw std::invalid_argument("Goal on a plain GoalPlant: only gain and pole goals");
  }
  WeightedGainSpec spec;
  spec.band = requirement_.focus;
  if (requirement_.weight.nx() > 0 || requirement_.weight.D.size() > 0) {
    spec.left = Replicate(requirement_.weight, plant_.nz);
  }
  gain_.emplace(plant_, std::move(spec), grid);
}

std::string Goal::MemoContext() const {
  std::string c = requirement_.id;
  c.push_back('\0');
  if (gain_) {
    const std::vector<double>& grid = gain_->grid();
    const std::int64_t points = gain_->NumGridPoints();  // counts w = +infinity when kept
    c.append(reinterpret_cast<const char*>(&points), sizeof(points));
    if (!grid.empty()) {
      c.append(reinterpret_cast<const char*>(grid.data()), sizeof(double) * grid.size());
    }
  }
  return c;
}

std::vector<GoalValue> Goal::Memoised(char kind, const Eigen::MatrixXd& K,
                                      const std::function<std::vector<GoalValue>()>& f) const {
  if (!plant_.memo) return f();
  return plant_.memo->Lookup(MemoKey(kind, MemoContext(), K), f);
}

GoalValue Goal::OnGrid(const Eigen::MatrixXd& K) const {
  return Memoised('g', K, [&]() -> std::vector<GoalValue> {
    if (IsPoleGoal()) {
      const PoleGoalValue p = EvaluatePoleGoal(plant_, requirement_.poles, K, true);
      return {GoalValue{p.value, std::nan(""), p.dK}};
    }
    return {gain_->OnGrid(K)};
  })[0];
}

std::vector<GoalValue> Goal::OnGridPoints(const Eigen::MatrixXd& K, bool with_gradient) const {
  return Memoised(with_gradient ? 'P' : 'p', K, [&]() -> std::vector<GoalValue> {
    if (IsPoleGoal()) {
      const PoleGoalValue p = EvaluatePoleGoal(plant_, requirement_.poles, K, with_gradient);
      return {GoalValue{p.value, std::nan(""), p.dK}};
    }
    return gain_->OnGridPoints(K, with_gradient);
  });
}

GoalValue Goal::CertifiedWithGradient(const Eigen::MatrixXd& K) const {
  if (IsPoleGoal()) return OnGrid(K);
  return Memoised('C', K,
                  [&]() -> std::vector<GoalValue> { return {gain_->CertifiedWithGradient(K)}; })[0];
}

GoalValue Goal::Certified(const Eigen::MatrixXd& K) const {
  return Memoised('c', K, [&]() -> std::vector<GoalValue> {
    if (IsPoleGoal()) {
      const PoleGoalValue p = EvaluatePoleGoal(plant_, requirement_.poles, K, false);
      return {GoalValue{p.value, std::nan(""), {}}};
    }
    return {gain_->Certified(K)};
  })[0];
}

void Goal::AddFrequency(double w) {
  if (gain_) gain_->AddFrequency(w);
}

}  // namespace ftc::goals
