#pragma once
// The generated airframe header: exactly the `struct Airframe` of the runtime contract
// (runtime/include/ftc/airframe_contract.h; tests/runtime/fixtures/paper_hexa.hpp is the
// hand-written instance), in the caller's namespace:
//
//   banner (tool version, SHA-256 of the resolved input; no timestamp), #pragma once,
//   namespace a { namespace b {  struct Airframe { static constexpr ... };  } }
//
// Members, in order: kName, kSourceHash; kNumRotors, kMass, kInertia[3], kGravity;
// kRotorThrustMin/Max, kMomentLimit[3], kThrustCoefficient, kRotorSpeedMax,
// kMotorTimeConstant, kCommandFilterTau; kBca[4][n] (eq. 4), kBcaPinv[n][4] (eq. 5),
// kLaeToLve[4][n] (eqs. 11-12 generalised); kMracAref, kMracB, kMracBr, kMracP (eqs. 18-21);
// k{XPitch,YRoll,Z,Psi}Degree and k...Gains[D+1][5 or 3] (section 5); kMracGamma[4],
// kMracThetaMax, kMracProjEpsilon.
//
// Deterministic: the same input gives the same bytes. Doubles are printed shortest
// round-trip (cpp_literal.h), integers as integers. The header is C++17, standard-library free,
// and compiles alone with -Wall -Wextra -Werror -pedantic -fno-exceptions -fno-rtti
// (tests/codegen). Throws std::invalid_argument for an input the contract cannot hold: a bad
// name, namespace or hash, a missing loop or a wrong gain count, a non-diagonal inertia
// (kInertia[3] is diagonal, the paper's assumption 1), or mis-sized derived data.

#include <string>

#include "codegen/codegen_input.h"

namespace ftc::codegen {

std::string EmitHeader(const CodegenInput& input);

}  // namespace ftc::codegen
