#pragma once
// The ftccodegen tool's work as a library function: an airframe file
// (synth/config/airframe_file.h) and a gains file (synth/config/gains_file.h, e.g.
// models/paper_gains.yaml) -> the header text (header_emitter.h). Until `ftcsynth --config`
// produces gains itself, this is how generated/*.hpp are made and checked.
//
// Provenance: kSourceHash = SHA-256 of ResolvedInputText(name, gravity, airframe, gains)
// (resolved_input.h), so editing comments in either file does not change the header.
//
// Errors: io::InputError for anything wrong in the files, the physically impossible airframes
// and the hover check included; a gain schedule that the header cannot hold (a loop missing,
// wrong gain count) or whose gains at gamma = 0 do not stabilise the MRAC reference model is an
// InputError on the gains file (line 0: it concerns the schedule as a whole).

#include <string>

namespace ftc::codegen {

struct FileCodegenRequest {
  std::string airframe_path;
  std::string gains_path;
  std::string name;            // kName and the default namespace ftc_generated::<name>
  std::string namespace_name;  // empty: "ftc_generated::" + name
  double gravity = 9.81;
  std::string tool_version;
};

std::string GenerateHeaderFromFiles(const FileCodegenRequest& request);

}  // namespace ftc::codegen
