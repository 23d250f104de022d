#pragma once
// sim/airframe_values.h - every number of a generated airframe header as plain run-time data,
// so that a design can be flown before its header exists (`ftcsynth --config` flies the gains
// it has just tuned, then writes the header; the design library fills this from the same
// values the header emitter writes).
//
// The members are those of the runtime contract (runtime/include/ftc/airframe_contract.h), row
// by row. RunScenario(scenario, values) converts them to an ftc::AirframeData of the rotor count
// (4 to kMaxRotors) with every gain surface padded to degree kMaxValuesDegree (exact: see
// airframe_data.h), so the controller it flies is bit-identical to the one compiled from the
// header with the same numbers (tests/sim/airframe_values_test.cc).
#include <string>
#include <vector>

#include "sim/plant.h"
#include "sim/run.h"
#include "sim/scenario.h"

namespace ftc::sim {

/// The largest gain-surface degree RunScenario(scenario, values) flies (that of a design
/// configuration: synth/config/design_config.h).
constexpr int kMaxValuesDegree = 6;

struct AirframeValues {
  std::string name;  ///< the config name (the header's kName)
  int num_rotors = 0;
  double mass = 0.0;
  double inertia[3] = {};
  double gravity = 9.81;
  double bca[4][kMaxRotors] = {};
  double bca_pinv[kMaxRotors][4] = {};
  double lae_to_lve[4][kMaxRotors] = {};
  double rotor_thrust_min = 0.0;
  double rotor_thrust_max = 0.0;
  double moment_limit[3] = {};
  double thrust_coefficient = 0.0;
  double rotor_speed_max = 0.0;
  double motor_time_constant = 0.0;
  double command_filter_tau = 0.0;
  /// Coefficient rows K_0 .. K_D of each surface: 5, 5, 3 and 3 gains per row.
  std::vector<std::vector<double>> x_pitch, y_roll, z, psi;
  double mrac_a_ref[10][10] = {};
  double mrac_b[10][4] = {};
  double mrac_b_r[10][4] = {};
  double mrac_p[10][10] = {};
  double mrac_gamma[4] = {};
  double mrac_theta_max = 0.0;
  double mrac_projection_epsilon = 0.0;

  /// The values of a generated header type.
  template <typename AF>
  static AirframeValues OfHeader();
};

/// Flies `values` (the scenario's airframe name is not used; the result's airframe is
/// values.name). Throws std::invalid_argument when the values cannot be flown: a rotor count
/// outside 4..kMaxRotors, an empty surface, a degree above kMaxValuesDegree or a row with the
/// wrong number of gains. Values the controller rejects (airframe_values_ok) fly as its
/// kBadConfig zero command, i.e. fall: such designs never pass a verification.
RunResult RunScenario(const Scenario& s, const AirframeValues& values,
                      const RunOptions& opt = RunOptions());

template <typename AF>
AirframeValues AirframeValues::OfHeader() {
  static_assert(AF::kNumRotors <= kMaxRotors, "raise ftc::sim::kMaxRotors");
  constexpr int n = AF::kNumRotors;
  AirframeValues v;
  v.name = AF::kName;
  v.num_rotors = n;
  v.mass = AF::kMass;
  v.gravity = AF::kGravity;
  for (int k = 0; k < 3; ++k) {
    v.inertia[k] = AF::kInertia[k];
    v.moment_limit[k] = AF::kMomentLimit[k];
  }
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < n; ++i) {
      v.bca[j][i] = AF::kBca[j][i];
      v.bca_pinv[i][j] = AF::kBcaPinv[i][j];
      v.lae_to_lve[j][i] = AF::kLaeToLve[j][i];
    }
  }
  v.rotor_thrust_min = AF::kRotorThrustMin;
  v.rotor_thrust_max = AF::kRotorThrustMax;
  v.thrust_coefficient = AF::kThrustCoefficient;
  v.rotor_speed_max = AF::kRotorSpeedMax;
  v.motor_time_constant = AF::kMotorTimeConstant;
  v.command_filter_tau = AF::kCommandFilterTau;
  auto rows = [](const auto& c) {
    std::vector<std::vector<double>> out;
    for (const auto& r : c) out.emplace_back(std::begin(r), std::end(r));
    return out;
  };
  v.x_pitch = rows(AF::kXPitchGains);
  v.y_roll = rows(AF::kYRollGains);
  v.z = rows(AF::kZGains);
  v.psi = rows(AF::kPsiGains);
  for (int a = 0; a < 10; ++a) {
    for (int b = 0; b < 10; ++b) {
      v.mrac_a_ref[a][b] = AF::kMracAref[a][b];
      v.mrac_p[a][b] = AF::kMracP[a][b];
    }
    for (int b = 0; b < 4; ++b) {
      v.mrac_b[a][b] = AF::kMracB[a][b];
      v.mrac_b_r[a][b] = AF::kMracBr[a][b];
    }
  }
  for (int k = 0; k < 4; ++k) v.mrac_gamma[k] = AF::kMracGamma[k];
  v.mrac_theta_max = AF::kMracThetaMax;
  v.mrac_projection_epsilon = AF::kMracProjEpsilon;
  return v;
}

}  // namespace ftc::sim
