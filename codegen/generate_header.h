#pragma once
// The header for a design (gains + airframe) with its provenance: kSourceHash is the SHA-256
// of ResolvedInputText(name, gravity, airframe, gains) (resolved_input.h), the namespace
// ftc_generated::<name>. Used by `ftcsynth --config` after synthesis and by ftccodegen.
// Throws std::invalid_argument when the gains cannot go into a header (a loop missing, wrong
// gain count, or gains at gamma = 0 that do not stabilise the MRAC reference model).

#include <string>

#include "synth/airframe/airframe.h"
#include "synth/control/gain_schedule.h"

namespace ftc::codegen {

std::string GenerateHeader(const std::string& name, const std::string& namespace_name,
                           double gravity, const airframe::Airframe& airframe,
                           control::GainSchedule gains, const std::string& tool_version);

}  // namespace ftc::codegen
