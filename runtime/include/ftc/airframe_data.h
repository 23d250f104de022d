// ftc/airframe_data.h - an airframe whose values are held in an object instead of a generated
// header's static constexpr members.
//
// A generated header fixes every value at compile time, which is what an autopilot wants. A
// design tool also needs to fly a design before its header exists (`ftcsynth --config` flies the
// gains it has just tuned, then writes the header): AirframeData has the members of the
// contract (airframe_contract.h) under the same names, as non-static members, and the sizes as
// template parameters. The runtime reads both kinds through an object (af.kMass), so a header
// and an AirframeData holding the header's numbers give bit-identical controllers.
//
// Degrees: a surface of lower degree is held with zero leading coefficient rows. Horner's
// evaluation (gain_schedule.h) of the padded surface is then exact: 0 * gamma + c = c for a
// finite gamma, so the rows below the true degree see the same operands as unpadded.
// Values are checked when a Controller is constructed (airframe_values_ok: kBadConfig).
#pragma once

#include "ftc/airframe_contract.h"

namespace ftc {

template <int N, int DX, int DY = DX, int DZ = DX, int DP = DX>
struct AirframeData {
  static constexpr bool kValuesInObject = true;
  static constexpr int kNumRotors = N;
  static constexpr int kXPitchDegree = DX;
  static constexpr int kYRollDegree = DY;
  static constexpr int kZDegree = DZ;
  static constexpr int kPsiDegree = DP;

  double kMass = 0.0;
  double kInertia[3] = {};
  double kGravity = 9.81;
  double kBca[4][N] = {};
  double kBcaPinv[N][4] = {};
  double kLaeToLve[4][N] = {};
  double kRotorThrustMin = 0.0;
  double kRotorThrustMax = 0.0;
  double kMomentLimit[3] = {};
  double kThrustCoefficient = 0.0;
  double kRotorSpeedMax = 0.0;
  double kMotorTimeConstant = 0.0;
  double kCommandFilterTau = 0.0;
  double kXPitchGains[DX + 1][5] = {};
  double kYRollGains[DY + 1][5] = {};
  double kZGains[DZ + 1][3] = {};
  double kPsiGains[DP + 1][3] = {};
  double kMracAref[kMracStates][kMracStates] = {};
  double kMracB[kMracStates][4] = {};
  double kMracBr[kMracStates][4] = {};
  double kMracP[kMracStates][kMracStates] = {};
  double kMracGamma[4] = {};
  double kMracThetaMax = 0.0;
  double kMracProjEpsilon = 0.0;
};

}  // namespace ftc
