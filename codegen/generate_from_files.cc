#include "codegen/generate_from_files.h"

#include <stdexcept>

#include "codegen/codegen_input.h"
#include "codegen/header_emitter.h"
#include "codegen/resolved_input.h"
#include "codegen/sha256.h"
#include "synth/config/airframe_file.h"
#include "synth/config/gains_file.h"
#include "synth/io/input_error.h"
#include "synth/io/yaml_node.h"

namespace ftc::codegen {

namespace {

bool IsIdentifier(const std::string& s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string GenerateHeaderFromFiles(const FileCodegenRequest& r) {
  // The name becomes kName and, by default, a namespace: a C++ identifier.
  if (!IsIdentifier(r.name)) {
    throw io::InputError("<command line>", 0, "--name", r.name,
                         "expected a C++ identifier (letters, digits, '_'), e.g. paper_hexa");
  }
  const airframe::Airframe airframe = config::LoadAirframeFile(r.airframe_path);
  config::CheckAirframeHover(io::Node::LoadFile(r.airframe_path)["airframe"], airframe,
                             r.gravity);
  control::GainSchedule gains = config::LoadGainsFile(r.gains_path);
  const std::string hash = Sha256Hex(ResolvedInputText(r.name, r.gravity, airframe, gains));
  const std::string ns = r.namespace_name.empty() ? "ftc_generated::" + r.name : r.namespace_name;
  CodegenInput input;
  try {
    input = MakeCodegenInput(r.name, ns, r.tool_version, hash, r.gravity, std::move(gains),
                             airframe);
    return EmitHeader(input);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(r.gains_path, 0, "loops", "", e.what());
  }
}

}  // namespace ftc::codegen
