#include "codegen/generate_header.h"

#include "codegen/codegen_input.h"
#include "codegen/header_emitter.h"
#include "codegen/resolved_input.h"
#include "codegen/sha256.h"

namespace ftc::codegen {

std::string GenerateHeader(const std::string& name, const std::string& namespace_name,
                           double gravity, const airframe::Airframe& airframe,
                           control::GainSchedule gains, const std::string& tool_version) {
  const std::string hash = Sha256Hex(ResolvedInputText(name, gravity, airframe, gains));
  const std::string ns = namespace_name.empty() ? "ftc_generated::" + name : namespace_name;
  const CodegenInput input =
      MakeCodegenInput(name, ns, tool_version, hash, gravity, std::move(gains), airframe);
  return EmitHeader(input);
}

}  // namespace ftc::codegen
