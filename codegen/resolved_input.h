#pragma once
// The canonical text of a resolved codegen input, whose SHA-256 is the header's provenance
// (kSourceHash, banner). Like acados, the input is hashed as resolved values with sorted keys,
// not as file bytes: comments, key order, formatting and file locations do not change the hash;
// any value that reaches the header does. One line of JSON, keys sorted at every level,
// numbers shortest round-trip:
//
//   {"airframe": {...}, "format": 1, "gains": {...}, "gravity": 9.81, "name": "paper_hexa"}
//
// "format" is bumped when this text changes meaning.

#include <string>

#include "synth/airframe/airframe.h"
#include "synth/control/gain_schedule.h"

namespace ftc::codegen {

std::string ResolvedInputText(const std::string& config_name, double gravity,
                              const airframe::Airframe& airframe,
                              const control::GainSchedule& gains);

}  // namespace ftc::codegen
