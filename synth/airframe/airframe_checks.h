#pragma once
// Checks that reject physically impossible or uncontrollable airframes, before anything is
// derived from them. Each problem names the field it is about, so that the YAML reader
// (synth/config/airframe_file.h) reports it at the right line.
//
// FindAirframeProblems (data only, no gravity):
//   * mass finite and > 0;
//   * inertia finite, symmetric (||I - I^T||_F <= kInertiaSymmetryTol ||I||_F) and positive
//     definite (Cholesky). The triangle inequalities of the principal moments are NOT
//     required: the public RotorS Firefly values (Ixx + Iyy < Izz) violate them;
//   * at least 4 rotors, finite positions, no two rotors closer than kMinRotorSeparation
//     (coaxial rotors, same x and y at different z, are allowed);
//   * k_T > 0; c = k_D / k_T > 0 (c = 0: no reaction torque, no yaw moment);
//   * 0 <= thrust_min < thrust_max <= k_T speed_max^2 (1 + kThrustSpeedTol); speed_max > 0;
//     motor time constant >= 0; command filter tau >= 0; moment limits > 0;
//   * MRAC: Gamma_j > 0, Q_jj > 0, 0 < theta_max < 1 (so that v = (I - Theta-hat) v0 cannot
//     vanish), projection epsilon > 0;
//   * layout: not all rotors with one spin (no yaw moment independent of thrust), rotors not
//     all on the x axis or all on the y axis (no roll / no pitch moment), and
//     rank B_CA = 4 (eq. 4: T, L, M, N independently producible; pseudo_inverse.h threshold).
// FindHoverProblems (needs gravity): the runtime allocates u = B_CA^+ v (eq. 5), so the hover
//   allocation u_h = B_CA^+ [m g 0 0 0]^T must lie strictly inside (thrust_min, thrust_max) for
//   every rotor: otherwise the vehicle cannot hover with this allocation, or has no thrust
//   margin left at hover for roll, pitch and yaw.

#include <string>
#include <vector>

#include "synth/airframe/airframe.h"

namespace ftc::airframe {

inline constexpr double kInertiaSymmetryTol = 1e-12;  // relative, Frobenius
inline constexpr double kMinRotorSeparation = 1e-3;   // m
inline constexpr double kThrustSpeedTol = 1e-12;      // relative slack on k_T w_max^2

enum class AirframeField {
  kMass,
  kInertia,
  kRotors,  // the layout as a whole
  kRotor,   // one rotor (AirframeProblem::rotor)
  kThrustCoefficient,
  kMomentConstant,
  kThrustMin,
  kThrustMax,
  kSpeedMax,
  kMotorTimeConstant,
  kMomentLimit,
  kCommandFilterTau,
  kMracGamma,
  kMracQ,
  kMracThetaMax,
  kMracProjectionEpsilon,
};

struct AirframeProblem {
  AirframeField field;
  int rotor = -1;  // 0-based, for kRotor
  std::string reason;
};

std::vector<AirframeProblem> FindAirframeProblems(const Airframe& airframe);
// Assumes FindAirframeProblems found nothing.
std::vector<AirframeProblem> FindHoverProblems(const Airframe& airframe, double gravity);

// Throws std::invalid_argument with the first problem (for callers that built the airframe
// in code; user input is checked by the YAML reader, which reports file and line).
void RequireValidAirframe(const Airframe& airframe);

}  // namespace ftc::airframe
