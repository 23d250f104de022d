#include "sim/fault_set.h"

#include <limits>
#include <stdexcept>

#include "synth/io/json.h"

namespace ftc::sim {
namespace {

// Fault levels in scenario names: shortest round-trip ("0.3", "0.95").
std::string Level(double lae) { return io::FormatDouble(lae); }

Scenario Base(const std::string& airframe, const std::string& name) {
  Scenario s;
  s.name = name;
  s.airframe = airframe;
  s.controller = ControllerKind::kFtc;
  s.fdd = FddSource::kRuntime;
  s.duration_s = 20.0;
  s.step_s = 0.001;
  s.control_period_s = 0.001;
  s.motor_dynamics = true;
  s.reference.type = ReferenceSpec::Type::kHover;
  s.reference.point[0] = 0.0;
  s.reference.point[1] = 0.0;
  s.reference.point[2] = 1.0;
  return s;
}

// Rotor k (1-based) at `lae` from `onset_s`, reached over `ramp_s`.
Fault At(int k, double lae, double onset_s = 5.0, double ramp_s = 0.0) {
  Fault f;
  f.rotor = k - 1;
  f.lae = lae;
  f.onset_s = onset_s;
  f.ramp_s = ramp_s;
  return f;
}

}  // namespace

std::vector<Scenario> VerificationFaultSet(const std::string& airframe, int n) {
  if (n < 4) throw std::invalid_argument("VerificationFaultSet: needs at least 4 rotors");
  std::vector<Scenario> out;
  for (int k = 1; k <= n; ++k) {
    for (double lae : {0.3, 0.5, 0.7, 0.9}) {
      Scenario s = Base(airframe, "single_r" + std::to_string(k) + "_" + Level(lae));
      s.faults = {At(k, lae)};
      out.push_back(s);
    }
  }
  for (int k = 2; k <= n; ++k) {
    Scenario s = Base(airframe, "pair_r1_r" + std::to_string(k));
    s.faults = {At(1, 0.2), At(k, 0.6)};
    out.push_back(s);
  }
  for (double lae : {0.8, 0.95}) {
    Scenario s = Base(airframe, "case1_" + Level(lae));
    s.faults = {At(1, 0.2), At(2, lae)};
    out.push_back(s);
  }
  const double yaws[2] = {0.8, -1.5};
  const Fault yaw_faults[2] = {At(1, 0.6), At(2, 0.7)};
  for (int i = 0; i < 2; ++i) {
    Scenario s = Base(airframe, "yawed_" + std::to_string(i + 1));
    s.reference.yaw = yaws[i];
    s.has_initial = true;
    s.initial_position[0] = 0.0;
    s.initial_position[1] = 0.0;
    s.initial_position[2] = 1.0;
    s.initial_yaw = yaws[i];
    s.faults = {yaw_faults[i]};
    out.push_back(s);
  }
  const double starts[3][3] = {{0.5, -0.5, 1.0}, {-0.4, 0.3, 1.5}, {0.3, 0.6, 0.7}};
  const Fault offset_faults[3] = {At(1, 0.6, 0.5), At(1, 0.6, 0.5), At(2, 0.5, 0.5)};
  for (int i = 0; i < 3; ++i) {
    Scenario s = Base(airframe, "offset_" + std::to_string(i + 1));
    s.has_initial = true;
    for (int a = 0; a < 3; ++a) s.initial_position[a] = starts[i][a];
    s.faults = {offset_faults[i]};
    out.push_back(s);
  }
  {
    Scenario s = Base(airframe, "sequential_1");
    s.faults = {At(1, 0.5, 4.0), At(1 + n / 2, 0.5, 9.0)};
    out.push_back(s);
    Scenario t = Base(airframe, "sequential_2");
    t.faults = {At(2, 0.4, 3.0), At(3, 0.4, 8.0)};
    out.push_back(t);
  }
  {
    Scenario s = Base(airframe, "ramp_1");
    s.faults = {At(1, 0.8, 5.0, 2.0)};
    out.push_back(s);
    Scenario t = Base(airframe, "ramp_2");
    t.faults = {At(2, 0.9, 5.0, 1.0)};
    out.push_back(t);
  }
  return out;
}

std::vector<FaultSetRun> FlyFaultSet(const std::vector<Scenario>& scenarios) {
  RunOptions opt;
  opt.keep_log = false;
  std::vector<FaultSetRun> out;
  out.reserve(scenarios.size());
  for (const Scenario& s : scenarios) out.push_back({s.name, RunScenario(s, opt).metrics});
  return out;
}

std::vector<FaultSetRun> FlyFaultSet(const std::vector<Scenario>& scenarios,
                                     const AirframeValues& values) {
  RunOptions opt;
  opt.keep_log = false;
  std::vector<FaultSetRun> out;
  out.reserve(scenarios.size());
  for (const Scenario& s : scenarios) out.push_back({s.name, RunScenario(s, values, opt).metrics});
  return out;
}

FaultSetComparison CompareFaultSets(const std::vector<FaultSetRun>& design,
                                    const std::vector<FaultSetRun>& reference) {
  if (design.size() != reference.size()) {
    throw std::invalid_argument("CompareFaultSets: " + std::to_string(design.size()) + " and " +
                                std::to_string(reference.size()) + " flights");
  }
  FaultSetComparison c;
  c.faults = static_cast<int>(design.size());
  int both = 0;
  for (std::size_t i = 0; i < design.size(); ++i) {
    if (design[i].name != reference[i].name) {
      throw std::invalid_argument("CompareFaultSets: flight " + std::to_string(i) + " is " +
                                  design[i].name + " and " + reference[i].name);
    }
    const Metrics& m = design[i].metrics;
    const Metrics& p = reference[i].metrics;
    c.design_survived += !m.crashed;
    c.reference_survived += !p.crashed;
    if (p.crashed) continue;
    if (m.crashed) ++c.lost;
    c.design_mean_max_error_m += m.max_position_error_m;
    c.reference_mean_max_error_m += p.max_position_error_m;
    ++both;
  }
  if (both > 0) {
    c.design_mean_max_error_m /= both;
    c.reference_mean_max_error_m /= both;
    c.ratio = c.design_mean_max_error_m / c.reference_mean_max_error_m;
  } else {
    c.ratio = std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

}  // namespace ftc::sim
