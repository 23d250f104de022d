// The "config" fuzz target (harness.h): design configuration, requirements, airframe and
// gains loaders on one text.
#include <optional>

#include "synth/config/airframe_file.h"
#include "synth/config/design_config.h"
#include "synth/config/gains_file.h"
#include "synth/config/requirements_file.h"
#include "synth/io/input_error.h"
#include "synth/io/yaml_node.h"
#include "tests/fuzz/harness.h"

namespace ftc::fuzz {
namespace {

// Runs one loader; counts a value as accepted and an InputError as rejected. Every other
// exception propagates (it is a bug).
template <typename F>
void Run(Outcome& out, F&& load) {
  try {
    load();
    ++out.accepted;
  } catch (const io::InputError&) {
    ++out.rejected;
  }
}

}  // namespace

Outcome RunConfigInput(const std::string& text) {
  const std::string name = FuzzInputName();
  Outcome out;
  // A syntax error is an InputError of Node::LoadString; one parse serves the four readers.
  std::optional<io::Node> root;
  try {
    root = io::Node::LoadString(text, name);
  } catch (const io::InputError&) {
    ++out.rejected;
    return out;
  }
  Run(out, [&] { config::ParseDesignConfig(*root); });
  Run(out, [&] { config::ParseRequirements(*root); });
  Run(out, [&] { config::ParseAirframeFile(*root); });
  Run(out, [&] { config::ParseGains(*root); });
  return out;
}

}  // namespace ftc::fuzz
